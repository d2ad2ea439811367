using System.Collections.Generic;
using OpenPbd.Dynamics;
using Unity.Mathematics;

namespace OpenPbd.Cli
{
    /// <summary>
    /// The problems of the C reference benchmark (../shared/bench/pbdbench.c), built the same way: XPBD sticks of rest
    /// 0.01 m and compliance 1e-6 m/N at h = 1/60/20 s; a 1000-particle chain with particle 0 pinned, and G x G cloths of
    /// structural sticks with row 0 pinned, sticks in natural (row-major, horizontal then vertical) order.
    /// </summary>
    public static class BenchProblems
    {
        public const float H = 1f / 60f / 20f;
        const float Rest = 0.01f, Compliance = 1e-6f;

        static Stick Link(int a, int b, StickModel model = StickModel.Xpbd) =>
            new Stick { A = a, B = b, RestLength = Rest, Compliance = Compliance, Model = model, Stiffness = 1f };

        public static VerletParticleSystem Chain(int n = 1000)
        {
            var particles = new List<Particle>();
            var sticks = new List<Stick>();
            for (int i = 0; i < n; i++) particles.Add(new Particle { Position = new float3(0.011f * i, 0.001f * (i % 7), 0f), Mass = 1f });
            for (int i = 0; i + 1 < n; i++) sticks.Add(Link(i, i + 1));
            return new VerletParticleSystem(particles, sticks, new[] { new Pin { Particle = 0, Anchor = particles[0].Position } });
        }

        /// <summary>An n^3 jelly lattice of 0.05 m spacing resting 1 mm above y = 0, with structural and diagonal sticks.</summary>
        public static VerletParticleSystem Jelly(int n)
        {
            var particles = new List<Particle>();
            var sticks = new List<Stick>();
            for (int x = 0; x < n; x++)
                for (int y = 0; y < n; y++)
                    for (int z = 0; z < n; z++)
                        particles.Add(new Particle { Position = new float3(0.05f * x, 0.021f + 0.05f * y, 0.05f * z), Mass = 0.05f, Radius = 0.02f });
            for (int a = 0; a < particles.Count; a++)
                for (int b = a + 1; b < particles.Count; b++)
                {
                    float d = math.distance(particles[a].Position, particles[b].Position);
                    if (d < 0.05f * 1.8f) sticks.Add(new Stick { A = a, B = b, RestLength = d, Compliance = 1e-5f, Damping = 0.2f, Model = StickModel.Xpbd, Stiffness = 1f });
                }
            return new VerletParticleSystem(particles, sticks, null);
        }

        /// <summary>A ground plane (friction 0.5) and <paramref name="distant"/> spheres far from the bench bodies.</summary>
        public static Collision.ColliderShape[] GroundAndDistantSpheres(int distant)
        {
            var shapes = new Collision.ColliderShape[distant + 1];
            shapes[0] = Collision.ColliderShape.Plane(float3.zero, new float3(0f, 1f, 0f));
            shapes[0].StaticFriction = shapes[0].DynamicFriction = 0.5f;
            for (int c = 1; c <= distant; c++) shapes[c] = Collision.ColliderShape.Sphere(new float3(50f + c, 20f, 0f), 0.5f);
            return shapes;
        }

        /// <summary>The C reference's g x g cloth: structural sticks of <paramref name="model"/>, the first row pinned.</summary>
        public static VerletParticleSystem Cloth(int g, StickModel model = StickModel.Xpbd)
        {
            ClothParts(g, model, out var particles, out var sticks, out var pins);
            return new VerletParticleSystem(particles, sticks, pins);
        }

        /// <summary>The parts of <see cref="Cloth"/>: particles row-major, sticks in natural order, the first row's pins.</summary>
        public static void ClothParts(int g, StickModel model, out List<Particle> particles, out List<Stick> sticks, out List<Pin> pins)
        {
            particles = new List<Particle>();
            sticks = new List<Stick>();
            pins = new List<Pin>();
            for (int j = 0; j < g; j++)
                for (int i = 0; i < g; i++)
                {
                    var p = new float3(0.0101f * i, 0.0003f * ((i * 7 + j * 3) % 5), 0.0099f * j);
                    if (j == 0) pins.Add(new Pin { Particle = particles.Count, Anchor = p });
                    particles.Add(new Particle { Position = p, Mass = 1f });
                }
            for (int k = 0; k < g * g; k++)
            {
                int i = k % g, j = k / g;
                if (i < g - 1) sticks.Add(Link(k, k + 1, model));
                if (j < g - 1) sticks.Add(Link(k, k + g, model));
            }
        }
    }
}
