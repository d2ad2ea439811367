using NUnit.Framework;
using OpenPbd.Constraints;
using OpenPbd.Dynamics;
using OpenPbd.Solver;
using Unity.Mathematics;

namespace OpenPbd.Editor.Tests.Solver
{
    /// <summary>Stick (distance constraint) projections against XPBD and PBD closed forms.</summary>
    public class StickTests
    {
        static void Xpbd(ref float3 da, ref float3 db, float3 offset, float wa, float wb, StickKind kind, ref float lambda)
        {
            var c = DistanceConstraint.SolveXpbd(da, db, offset, wa, wb, 1f, 0f, 0f, kind, 100f, lambda);
            c.Apply(ref da, ref db, wa, wb);
            lambda += c.DeltaLambda;
        }

        [Test]
        public void RigidXpbdProjectionSatisfiesTheConstraintAndConservesMomentum()
        {
            float3 a0 = new float3(0f, 0f, 0f), b0 = new float3(2f, 0f, 0f), da = float3.zero, db = float3.zero;
            float lambda = 0f;
            Xpbd(ref da, ref db, a0 - b0, 1f, 0.25f, StickKind.Bilateral, ref lambda);
            Assert.That(math.distance(a0 + da, b0 + db), Is.EqualTo(1f).Within(1e-6f));
            Assert.That(1f * da.x + 4f * db.x, Is.EqualTo(0f).Within(1e-6f), "m_a da + m_b db = 0");
            Assert.That(lambda, Is.EqualTo(-0.8f).Within(1e-6f), "dlambda = -C / (wa + wb)");
        }

        [Test]
        public void UnilateralSticksActOnlyOnTheirSide()
        {
            float3 da = float3.zero, db = float3.zero, offset = new float3(-0.5f, 0f, 0f); // b 0.5 m from a, rest 1 m
            float lambda = 0f;
            Xpbd(ref da, ref db, offset, 1f, 1f, StickKind.TensionOnly, ref lambda);
            Assert.That(db.x, Is.EqualTo(0f), "a rope does not push");
            Xpbd(ref da, ref db, offset, 1f, 1f, StickKind.CompressionOnly, ref lambda);
            Assert.That(math.length(offset + da - db), Is.EqualTo(1f).Within(1e-6f), "a support pushes");
            da = db = float3.zero;
            offset = new float3(-3f, 0f, 0f);
            Xpbd(ref da, ref db, offset, 1f, 1f, StickKind.CompressionOnly, ref lambda);
            Assert.That(db.x, Is.EqualTo(0f), "a support does not pull");
        }

        [Test]
        public void PbdProjectionRemovesTheFractionKOfTheError()
        {
            float3 da = float3.zero, db = float3.zero, offset = new float3(-2f, 0f, 0f);
            var c = DistanceConstraint.SolvePbd(da, db, offset, 1f, 1f, 1f, 0.25f, StickKind.Bilateral);
            c.Apply(ref da, ref db, 1f, 1f);
            Assert.That(math.length(offset + da - db), Is.EqualTo(1.75f).Within(1e-6f));
            Assert.That(da.x + db.x, Is.EqualTo(0f).Within(1e-7f), "equal masses move equally");
        }

        [Test]
        public void DegenerateSticksAreSkippedWithoutNaN()
        {
            var apart = new float3(-2f, 0f, 0f);
            var coincident = DistanceConstraint.SolveXpbd(float3.zero, float3.zero, float3.zero, 1f, 1f, 1f, 0f, 0f, StickKind.Bilateral, 100f, 0f);
            var bothPinned = DistanceConstraint.SolveXpbd(float3.zero, float3.zero, apart, 0f, 0f, 1f, 0f, 0f, StickKind.Bilateral, 100f, 0f);
            var pbdPinned = DistanceConstraint.SolvePbd(float3.zero, float3.zero, apart, 0f, 0f, 1f, 1f, StickKind.Bilateral);
            var pbdCoincident = DistanceConstraint.SolvePbd(float3.zero, float3.zero, float3.zero, 1f, 1f, 1f, 1f, StickKind.Bilateral);
            foreach (var c in new[] { coincident, bothPinned, pbdPinned, pbdCoincident })
            {
                Assert.That(c.DeltaLambda, Is.EqualTo(0f));
                Assert.That(math.all(c.Direction == float3.zero), Is.True);
            }
        }

        [Test]
        public void EffectiveStiffnessRemovesTheSameFractionInNIterations()
        {
            float k = 0.1f;
            float kn = DistanceConstraint.EffectiveStiffness(k, 5);
            Assert.That(1f - math.pow(1f - kn, 5f), Is.EqualTo(k).Within(1e-6f));
            Assert.That(DistanceConstraint.EffectiveStiffness(k, 1), Is.EqualTo(k));
        }

        static readonly int[][] SubstepIterationPairs = { new[] { 1, 1 }, new[] { 1, 10 }, new[] { 10, 1 }, new[] { 20, 1 }, new[] { 5, 5 } };
        static readonly float[] Compliances = { 1e-6f, 1e-3f, 1e-1f };

        [Test]
        public void XpbdSpringSettlesAtMgAlpha([ValueSource(nameof(Compliances))] float alpha, [ValueSource(nameof(SubstepIterationPairs))] int[] pair)
        {
            const float m = 1f, g = 10f;
            const float rest = 0.01f; // short, so float positions resolve the 1e-5 m sag of alpha = 1e-6 to 1e-4
            var particles = new[] { Bodies.At(float3.zero), Bodies.At(new float3(0f, -rest, 0f), m) };
            float criticalDamping = 2f * math.sqrt(m / alpha);
            var sticks = new[] { Bodies.Xpbd(0, 1, rest, alpha, criticalDamping) };
            var system = new VerletParticleSystem(particles, sticks, new[] { new Pin { Particle = 0, Anchor = float3.zero } });
            using var sim = new SoftbodySimulation(system, Bodies.Settings(1f / 60f, pair[0], pair[1], new float3(0f, -g, 0f)));
            for (int f = 0; f < 600; f++) sim.Step();
            float elongation = -system.Positions[1].y - rest;
            Assert.That(elongation, Is.EqualTo(m * g * alpha).Within(1e-3f * m * g * alpha));
        }

        [TestCase(false, 1, 0.1f, 2.5e-2f)]
        [TestCase(false, 5, 0.1f, 4.005e-3f)]
        [TestCase(true, 5, 0.1f, 2.5e-2f)]
        public void PbdSpringSettlesAtTheIterationDependentSag(bool correct, int iterations, float k, float expected)
        {
            // PBD fixed point: e = g h^2 (1-k')^n / (1 - (1-k')^n); with k' = 1-(1-k)^(1/n) it is g h^2 (1-k)/k for any n.
            const float g = 10f, h = 1f / 60f;
            float kk = correct ? DistanceConstraint.EffectiveStiffness(k, iterations) : k;
            float q = math.pow(1f - kk, iterations);
            Assert.That(g * h * h * q / (1f - q), Is.EqualTo(expected).Within(0.01f * expected), "the closed form itself");
            var particles = new[] { Bodies.At(float3.zero), Bodies.At(new float3(0f, -1f, 0f)) };
            var system = new VerletParticleSystem(particles, new[] { Bodies.Pbd(0, 1, 1f, k) }, new[] { new Pin { Particle = 0, Anchor = float3.zero } });
            var s = Bodies.Settings(h, 1, iterations, new float3(0f, -g, 0f));
            s.CorrectPbdStiffness = correct;
            s.Drag = 0.05f;
            using var sim = new SoftbodySimulation(system, s);
            for (int f = 0; f < 2000; f++) sim.Step();
            Assert.That(-system.Positions[1].y - 1f, Is.EqualTo(g * h * h * q / (1f - q)).Within(1e-3f * expected + 1e-7f));
        }

        [TestCase(1f / 60f)]
        [TestCase(1f / 600f)]
        public void XpbdOscillatorHasTheImplicitEulerPeriod(float h)
        {
            const float alpha = 1e-3f, m = 1f;
            var particles = new[] { Bodies.At(float3.zero), Bodies.At(new float3(1.5f, 0f, 0f), m) };
            var system = new VerletParticleSystem(particles, new[] { Bodies.Xpbd(0, 1, 1f, alpha) }, new[] { new Pin { Particle = 0, Anchor = float3.zero } });
            using var sim = new SoftbodySimulation(system, Bodies.Settings(h, 1, 1, float3.zero));
            double omega = 1.0 / System.Math.Sqrt(m * alpha);
            double expected = 2.0 * System.Math.PI * h / System.Math.Atan(omega * h);
            var crossings = new System.Collections.Generic.List<double>();
            double previous = 0.5, t = 0;
            int frames = (int)(4 * expected / h) + 2;
            for (int f = 0; f < frames && crossings.Count < 5; f++)
            {
                sim.Step();
                t += h;
                double x = system.Positions[1].x - 1.0;
                if (previous > 0 && x <= 0 || previous < 0 && x >= 0) crossings.Add(t - h * x / (x - previous));
                previous = x;
            }
            Assert.That(crossings.Count, Is.GreaterThanOrEqualTo(5));
            double period = (crossings[4] - crossings[0]) / 2.0;
            Assert.That(period, Is.EqualTo(expected).Within(0.005 * expected));
        }

        [Test]
        public void HangingChainTopForceIsTheWeightBelowEvenWithOneIteration([Values(10, 100)] int substeps)
        {
            using var sim = new SoftbodySimulation(Bodies.Chain(20, 0.01f, 0f), Bodies.Settings(1f / 60f, substeps, 1, new float3(0f, -10f, 0f)));
            for (int f = 0; f < 1000; f++) sim.Step();
            float h = sim.PreviousSubstep;
            float topForce = math.abs(sim.System.Lambdas[sim.System.StickSlot(0)]) / (h * h);
            Assert.That(topForce, Is.EqualTo(190f).Within(0.005f * 190f));
        }

        static float Stretch(int count, float bottomMass, int substeps, int iterations, int frames)
        {
            using var sim = new SoftbodySimulation(Bodies.Chain(count, 0.01f, 0f, bottomMass), Bodies.Settings(1f / 60f, substeps, iterations, new float3(0f, -10f, 0f)));
            for (int f = 0; f < frames; f++) sim.Step();
            for (int i = 0; i < sim.System.ParticleCount; i++) Assert.That(math.all(math.isfinite(sim.System.Positions[i])), Is.True, $"particle {i}");
            return Bodies.ChainLength(sim.System) - 0.01f * (count - 1);
        }

        [Test]
        public void SmallStepsStretchTheChainLessThanManyIterations()
        {
            float substeps = Stretch(20, 1f, 100, 1, 200), iterations = Stretch(20, 1f, 1, 100, 200);
            Assert.That(substeps * 20f, Is.LessThan(iterations), $"stretch {substeps} m with 100 substeps vs {iterations} m with 100 iterations");
        }

        [Test]
        public void HeavyBottomMassStaysFiniteAndSmallStepsWinByFiftyTimes()
        {
            float substeps = Stretch(20, 1e5f, 100, 1, 1000), iterations = Stretch(20, 1e5f, 1, 100, 1000);
            Assert.That(substeps * 50f, Is.LessThan(iterations), $"stretch {substeps} m with 100 substeps vs {iterations} m with 100 iterations");
        }
    }
}
