using System;
using NUnit.Framework;
using OpenPbd.Dynamics;
using OpenPbd.Solver;
using Unity.Mathematics;

namespace OpenPbd.Editor.Tests.Solver
{
    /// <summary>Bad input is rejected by name and value; degenerate constraints never produce NaN.</summary>
    public class RobustnessTests
    {
        static void AssertAllFinite(VerletParticleSystem s)
        {
            for (int i = 0; i < s.ParticleCount; i++)
            {
                Assert.That(math.all(math.isfinite(s.Positions[i])), Is.True, $"position {i}");
                Assert.That(math.all(math.isfinite(s.Velocities[i])), Is.True, $"velocity {i}");
            }
            for (int i = 0; i < s.StickCount; i++) Assert.That(math.isfinite(s.Lambdas[i]), Is.True, $"lambda {i}");
        }

        [Test]
        public void DegenerateBodyRunsAThousandFramesWithoutNaN()
        {
            var particles = new[]
            {
                Bodies.At(new float3(0f, 1f, 0f)), Bodies.At(new float3(0f, 1f, 0f)),       // coincident
                Bodies.At(new float3(1f, 1f, 0f)), Bodies.At(new float3(2f, 1f, 0f)),       // both pinned
                Bodies.At(new float3(3f, 1f, 0f), 1e-6f), Bodies.At(new float3(3f, 0f, 0f), 1e6f),
            };
            var sticks = new[]
            {
                Bodies.Xpbd(0, 1, 0f, 0f), Bodies.Xpbd(0, 1, 0.5f, 1e-3f, 10f), Bodies.Xpbd(2, 3, 1f, 0f),
                Bodies.Xpbd(3, 4, 1f, 0f), Bodies.Xpbd(4, 5, 0f, 0f), Bodies.Pbd(0, 1, 0f, 1f),
            };
            var pins = new[] { new Pin { Particle = 2, Anchor = new float3(1f, 1f, 0f) }, new Pin { Particle = 3, Anchor = new float3(2f, 1f, 0f) } };
            foreach (SolverMode mode in new[] { SolverMode.Sequential, SolverMode.Colored })
            {
                var s = Bodies.Settings(1f / 60f, 4, 3, new float3(0f, -9.81f, 0f));
                s.Mode = mode;
                using var sim = new SoftbodySimulation(new VerletParticleSystem(particles, sticks, pins), s);
                for (int f = 0; f < 1000; f++) sim.Step(f % 7 == 0 ? 0.3f : 1f / 60f);
                AssertAllFinite(sim.System);
            }
        }

        static void ThrowsNaming(string parameter, TestDelegate code)
        {
            var e = Assert.Throws<ArgumentException>(code);
            Assert.That(e.ParamName, Is.EqualTo(parameter));
        }

        [Test]
        public void BadParticlesAreRejected()
        {
            ThrowsNaming("particles[0].Mass", () => new VerletParticleSystem(new[] { Bodies.At(float3.zero, 0f) }, null, null));
            ThrowsNaming("particles[0].Mass", () => new VerletParticleSystem(new[] { Bodies.At(float3.zero, -2f) }, null, null));
            ThrowsNaming("particles[0].Position", () => new VerletParticleSystem(new[] { Bodies.At(new float3(float.NaN, 0f, 0f)) }, null, null));
            ThrowsNaming("pins[0].Particle", () => new VerletParticleSystem(new[] { Bodies.At(float3.zero) }, null, new[] { new Pin { Particle = 3 } }));
        }

        [Test]
        public void BadSticksAreRejected()
        {
            var two = new[] { Bodies.At(float3.zero), Bodies.At(new float3(1f, 0f, 0f)) };
            ThrowsNaming("sticks[0]", () => new VerletParticleSystem(two, new[] { Bodies.Xpbd(1, 1, 1f, 0f) }, null));
            ThrowsNaming("sticks[0].B", () => new VerletParticleSystem(two, new[] { Bodies.Xpbd(0, 2, 1f, 0f) }, null));
            ThrowsNaming("sticks[0].RestLength", () => new VerletParticleSystem(two, new[] { Bodies.Xpbd(0, 1, float.NaN, 0f) }, null));
            ThrowsNaming("sticks[0].Compliance", () => new VerletParticleSystem(two, new[] { Bodies.Xpbd(0, 1, 1f, -1f) }, null));
            ThrowsNaming("sticks[0].Stiffness", () => new VerletParticleSystem(two, new[] { Bodies.Pbd(0, 1, 1f, 1.5f) }, null));
        }

        [Test]
        public void BadStepsAndSettingsAreRejected()
        {
            using var sim = new SoftbodySimulation(new VerletParticleSystem(new[] { Bodies.At(float3.zero) }, null, null), SolverSettings.Default);
            ThrowsNaming("dt", () => sim.Step(0f));
            ThrowsNaming("dt", () => sim.Step(-1f / 60f));
            ThrowsNaming("dt", () => sim.Step(float.NaN));
            ThrowsNaming("dt", () => sim.Step(float.PositiveInfinity));
            var s = SolverSettings.Default;
            s.Substeps = 0;
            ThrowsNaming("Substeps", () => sim.Settings = s);
            s = SolverSettings.Default;
            s.Gravity = new float3(0f, float.NaN, 0f);
            ThrowsNaming("Gravity", () => sim.Settings = s);
            s = SolverSettings.Default;
            s.Iterations = 0;
            ThrowsNaming("Iterations", () => sim.Settings = s);
            ThrowsNaming("force", () => sim.System.AddForce(0, new float3(float.PositiveInfinity, 0f, 0f)));
            ThrowsNaming("velocity", () => sim.SetVelocity(0, new float3(float.NaN, 0f, 0f)));
            ThrowsNaming("index", () => sim.System.AddForce(1, float3.zero));
            Assert.That(math.all(math.isfinite(sim.System.Positions[0])), Is.True, "rejected input left the state alone");
        }

        [Test]
        public void MovingAnchorDragsTheBody()
        {
            using var sim = new SoftbodySimulation(Bodies.Chain(5, 0.1f, 0f), Bodies.Settings(1f / 60f, 10, 1, float3.zero));
            for (int f = 1; f <= 120; f++)
            {
                sim.System.SetAnchor(0, new float3(0.01f * f, 0f, 0f));
                sim.Step();
            }
            Assert.That(sim.System.Positions[0].x, Is.EqualTo(1.2f).Within(1e-5f));
            Assert.That(sim.System.Positions[4].x, Is.GreaterThan(0.5f), "the tail follows the dragged pin");
            for (int i = 0; i < 4; i++) Assert.That(math.distance(sim.System.Positions[i], sim.System.Positions[i + 1]), Is.EqualTo(0.1f).Within(2e-3f));
        }
    }
}
