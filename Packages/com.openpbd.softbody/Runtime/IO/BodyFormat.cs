namespace OpenPbd.IO
{
    /// <summary>The file formats a soft body's particle graph can be read from.</summary>
    public enum BodyFormat : byte
    {
        /// <summary>The JSON particle configuration (<see cref="ParticleConfigReader"/>).</summary>
        Json = 0,

        /// <summary>BeamNG-style JBeam (<see cref="JBeam.JBeamLoader"/>).</summary>
        JBeam = 1,
    }
}
