using System.Collections.Generic;
using OpenPbd.Collision;
using OpenPbd.Dynamics;
using OpenPbd.Solver;

namespace OpenPbd.IO
{
    /// <summary>
    /// A particle graph as read from a configuration file: solver settings, particles (with their ids), sticks and pins.
    /// Particle velocities are the instantaneous velocities of the file.
    /// </summary>
    public sealed class ParticleConfig
    {
        public SolverSettings Solver;
        /// <summary>The particles' ids by index (numbered ids, "p0", "p1", ..., are held as a prefix and a count).</summary>
        public readonly ParticleIdList ParticleIds = new ParticleIdList();
        public readonly List<Particle> Particles = new List<Particle>();
        public readonly List<Stick> Sticks = new List<Stick>();
        public readonly List<Pin> Pins = new List<Pin>();
        /// <summary>Plastic and breaking limits, one per stick, or empty when no stick yields or breaks.</summary>
        public readonly List<StickLimit> Limits = new List<StickLimit>();

        /// <summary>Colliders of the scene, and the meshes their Mesh colliders refer to.</summary>
        public readonly List<ColliderShape> Colliders = new List<ColliderShape>();
        public readonly List<CollisionMesh> Meshes = new List<CollisionMesh>();
        public CollisionSettings Collision = CollisionSettings.Default;

        /// <summary>
        /// A new simulation of this graph (with a <see cref="CollisionSolver"/> it owns when there are colliders); each
        /// particle starts with its velocity, consistently for Verlet.
        /// </summary>
        public SoftbodySimulation CreateSimulation()
        {
            var system = new VerletParticleSystem(Particles, Sticks, Pins, Limits.Count > 0 ? Limits : null);
            var simulation = new SoftbodySimulation(system, Solver);
            if (Colliders.Count > 0) simulation.AddConstraintSolver(new CollisionSolver(Colliders, Meshes, Collision), true);
            for (int i = 0; i < Particles.Count; i++) simulation.SetVelocity(i, Particles[i].Velocity);
            return simulation;
        }
    }
}
