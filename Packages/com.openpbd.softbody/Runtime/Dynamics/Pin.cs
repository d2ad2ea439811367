using Unity.Mathematics;

namespace OpenPbd.Dynamics
{
    /// <summary>A particle held at an anchor (the thesis' fixed particle). Moving the anchor drags the body.</summary>
    public struct Pin
    {
        /// <summary>Index of the pinned particle.</summary>
        public int Particle;

        /// <summary>Where the particle is held, in metres.</summary>
        public float3 Anchor;
    }
}
