using System.Collections.Generic;
using OpenPbd.Dynamics;
using OpenPbd.Solver;
using Unity.Mathematics;

namespace OpenPbd.Editor.Tests.Solver
{
    /// <summary>Small bodies with known analytic behaviour, built for the solver tests.</summary>
    static class Bodies
    {
        public static Particle At(float3 position, float mass = 1f) =>
            new Particle { Position = position, Mass = mass };

        public static Stick Xpbd(int a, int b, float rest, float compliance, float damping = 0f, StickKind kind = StickKind.Bilateral) =>
            new Stick { A = a, B = b, RestLength = rest, Compliance = compliance, Damping = damping, Kind = kind, Model = StickModel.Xpbd, Stiffness = 1f };

        public static Stick Pbd(int a, int b, float rest, float stiffness) =>
            new Stick { A = a, B = b, RestLength = rest, Stiffness = stiffness, Model = StickModel.Pbd };

        public static SolverSettings Settings(float dt, int substeps, int iterations, float3 gravity) =>
            WithSolver(SolverSettings.Default, dt, substeps, iterations, gravity);

        static SolverSettings WithSolver(SolverSettings s, float dt, int substeps, int iterations, float3 gravity)
        {
            s.Dt = dt;
            s.Substeps = substeps;
            s.Iterations = iterations;
            s.Gravity = gravity;
            s.MaxSpeed = 1e6f;
            return s;
        }

        /// <summary>A vertical chain hanging at rest length from a pinned particle 0, <paramref name="count"/> particles.</summary>
        public static VerletParticleSystem Chain(int count, float spacing, float compliance, float bottomMass = 1f)
        {
            var particles = new List<Particle>();
            var sticks = new List<Stick>();
            for (int i = 0; i < count; i++) particles.Add(At(new float3(0f, -spacing * i, 0f), i == count - 1 ? bottomMass : 1f));
            for (int i = 0; i + 1 < count; i++) sticks.Add(Xpbd(i, i + 1, spacing, compliance));
            return new VerletParticleSystem(particles, sticks, new[] { new Pin { Particle = 0, Anchor = particles[0].Position } });
        }

        /// <summary>A G x G cloth of structural sticks in the xz plane, row 0 pinned (the C reference benchmark's grid).</summary>
        public static VerletParticleSystem Cloth(int g, float spacing, float compliance)
        {
            var particles = new List<Particle>();
            var sticks = new List<Stick>();
            var pins = new List<Pin>();
            for (int j = 0; j < g; j++)
                for (int i = 0; i < g; i++)
                {
                    var p = new float3(spacing * i, 0.0003f * ((i * 7 + j * 3) % 5), spacing * j);
                    particles.Add(At(p));
                    if (j == 0) pins.Add(new Pin { Particle = i, Anchor = p });
                }
            for (int k = 0; k < g * g; k++)
            {
                int i = k % g, j = k / g;
                if (i < g - 1) sticks.Add(Xpbd(k, k + 1, spacing, compliance));
                if (j < g - 1) sticks.Add(Xpbd(k, k + g, spacing, compliance));
            }
            return new VerletParticleSystem(particles, sticks, pins);
        }

        public static float ChainLength(VerletParticleSystem s)
        {
            float length = 0f;
            for (int i = 0; i + 1 < s.ParticleCount; i++) length += math.distance(s.Positions[i], s.Positions[i + 1]);
            return length;
        }
    }
}
