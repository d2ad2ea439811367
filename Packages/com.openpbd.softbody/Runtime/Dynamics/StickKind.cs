namespace OpenPbd.Dynamics
{
    /// <summary>Which side of its rest length a stick resists.</summary>
    public enum StickKind : byte
    {
        /// <summary>Resists stretching and compression (a rod or a JBeam NORMAL beam).</summary>
        Bilateral = 0,

        /// <summary>Resists compression only: acts when shorter than its rest length (a JBeam SUPPORT beam).</summary>
        CompressionOnly = 1,

        /// <summary>Resists stretching only: acts when longer than its rest length (a rope).</summary>
        TensionOnly = 2,

        /// <summary>Broken past its strength (see <see cref="StickLimit"/>): never acts again.</summary>
        Broken = 3,
    }
}
