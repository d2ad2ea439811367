using Unity.Mathematics;

namespace OpenPbd.Collision
{
    /// <summary>A candidate contact of one particle with one collider for the frame, and its state in the current substep.</summary>
    public struct Contact
    {
        public int Particle;
        public int Collider;
        /// <summary>Outward collider normal at the contact, valid while <see cref="Touching"/>.</summary>
        public float3 Normal;
        /// <summary>The normal velocity (m/s, negative approaching) before the position solve, for restitution.</summary>
        public float ApproachVelocity;
        /// <summary>Whether the particle touched the collider in this substep.</summary>
        public bool Touching;
    }
}
