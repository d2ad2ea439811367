using Unity.Mathematics;

namespace OpenPbd.Dynamics
{
    /// <summary>
    /// A point mass of a <see cref="VerletParticleSystem"/> (the thesis' Particle): its position, its velocity, its mass
    /// and the force accumulated for the current frame. The solver uses the velocity form of Verlet: Velocity is the mean
    /// velocity over the last substep h, so the thesis' previous position is Position - Velocity h. A pinned particle has
    /// inverse mass 0: constraints never move it.
    /// </summary>
    public struct Particle
    {
        /// <summary>Position in metres.</summary>
        public float3 Position;

        /// <summary>Mean velocity over the last substep, in m/s (previous position = Position - Velocity h).</summary>
        public float3 Velocity;

        /// <summary>Mass in kg (kept for pinned particles too, for energy and reports).</summary>
        public float Mass;

        /// <summary>1 / Mass, or 0 for a pinned particle.</summary>
        public float InverseMass;

        /// <summary>External force in N accumulated for the current frame; cleared after each frame.</summary>
        public float3 Force;

        /// <summary>Collision radius in m; 0 uses the collision solver's default radius.</summary>
        public float Radius;
    }
}
