using System;
using System.Collections.Generic;
using NUnit.Framework;
using OpenPbd.Constraints;
using OpenPbd.Dynamics;
using OpenPbd.Solver;
using Unity.Jobs;
using Unity.Mathematics;

namespace OpenPbd.Editor.Tests.Solver
{
    /// <summary>
    /// <see cref="SimulationWorld"/>: stepping simulations together changes nothing for bodies apart (bit for bit against
    /// stepping each alone), and bodies in different systems that meet collide (<see cref="ParticleContactConstraint"/>):
    /// they do not pass through each other, momentum is conserved, and an island steps with one substep count.
    /// </summary>
    public class SimulationWorldTests
    {
        readonly List<SoftbodySimulation> m_Owned = new List<SoftbodySimulation>();
        readonly List<FrameStep> m_Steps = new List<FrameStep>();
        SimulationWorld m_World;

        [SetUp] public void SetUp() => m_World = new SimulationWorld();

        [TearDown]
        public void TearDown()
        {
            m_World.Dispose();
            foreach (var s in m_Owned) s.Dispose();
            m_Owned.Clear();
        }

        SoftbodySimulation Own(SoftbodySimulation s) { m_Owned.Add(s); return s; }

        static WorldMember Member(SoftbodySimulation s, float radius = 0.1f, int layer = 0, int mask = ~0) =>
            new WorldMember { Simulation = s, DefaultRadius = radius, Layer = layer, CollisionMask = mask, MaxDepenetrationSpeed = 1f };

        /// <summary>One free particle at <paramref name="x"/> (world) moving at <paramref name="v"/>, no gravity, in a system whose origin is <paramref name="origin"/>.</summary>
        SoftbodySimulation Ball(float3 x, float3 v, int substeps = 4, double3 origin = default, float mass = 1f)
        {
            var system = new VerletParticleSystem(new[] { Bodies.At(x - (float3)origin, mass) }, new Stick[0], new Pin[0], new StickLimit[0], origin);
            var sim = Own(new SoftbodySimulation(system, Bodies.Settings(1f / 60f, substeps, 2, float3.zero)));
            sim.SetVelocity(0, v);
            return sim;
        }

        [Test]
        public void ProjectSeparatesAnOverlappingPairInProportionToInverseMassAndConservesMomentum()
        {
            // |a - b| = 0.5 against a rest of 1: C = -0.5, shared 1 : 3 by w_a = 1 (1 kg) and w_b = 3 (1/3 kg).
            float3 da = float3.zero, db = float3.zero;
            Assert.That(ParticleContactConstraint.Project(new float3(0.5f, 0f, 0f), float3.zero, 1f, 3f, 1f, float.PositiveInfinity, ref da, ref db), Is.True);
            Assert.That(da.x, Is.EqualTo(0.125f).Within(1e-7f));
            Assert.That(db.x, Is.EqualTo(-0.375f).Within(1e-7f));
            Assert.That(0.5f + da.x - db.x, Is.EqualTo(1f).Within(1e-6f), "at the rest distance after one projection");
            Assert.That(1f * da.x + (1f / 3f) * db.x, Is.EqualTo(0f).Within(1e-7f), "m_a dx_a + m_b dx_b = 0");
            Assert.That(da.y + da.z + db.y + db.z, Is.EqualTo(0f), "along the line of centres only");
        }

        [TestCase(2f, 0f, 1f, 1f, TestName = "Apart")]
        [TestCase(0.5f, 0f, 0f, 0f, TestName = "BothPinned")]
        [TestCase(0f, 0f, 1f, 1f, TestName = "Coincident")]
        public void ProjectLeavesAloneWhatItCannotOrNeedNotSeparate(float x, float unused, float wa, float wb)
        {
            float3 da = new float3(1f, 2f, 3f), db = new float3(4f, 5f, 6f);
            Assert.That(ParticleContactConstraint.Project(new float3(x, 0f, 0f), float3.zero, wa, wb, 1f, float.PositiveInfinity, ref da, ref db), Is.False);
            Assert.That(da, Is.EqualTo(new float3(1f, 2f, 3f)));
            Assert.That(db, Is.EqualTo(new float3(4f, 5f, 6f)));
        }

        [TestCase(SolverMode.Sequential)]
        [TestCase(SolverMode.Colored)]
        public void BodiesApartSteppedTogetherMatchEachSteppedAloneBitForBit(SolverMode mode)
        {
            var together = new List<WorldMember>();
            var alone = new List<SoftbodySimulation>();
            for (int k = 0; k < 6; k++)
            {
                SoftbodySimulation Make()
                {
                    var system = k % 2 == 0 ? Bodies.Chain(12 + k, 0.1f, 1e-6f) : Bodies.Cloth(6 + k, 0.1f, 1e-5f);
                    var settings = Bodies.Settings(1f / 60f, 3 + k, 1 + k % 3, new float3(0f, -9.81f, 0f));
                    settings.Mode = mode;
                    var sim = Own(new SoftbodySimulation(system, settings));
                    sim.System.ShiftOrigin(new double3(10.0 * k, 0.0, 0.0)); // 10 m apart: no contacts
                    return sim;
                }
                together.Add(Member(Make()));
                alone.Add(Make());
            }
            for (int frame = 0; frame < 30; frame++)
            {
                m_World.Step(together, 1f / 60f, m_Steps);
                foreach (var s in alone) s.Step(1f / 60f);
            }
            Assert.That(m_World.LastBodyPairs, Is.EqualTo(0), "nothing touched");
            for (int k = 0; k < alone.Count; k++)
            {
                Assert.That(m_Steps[k].Substeps, Is.EqualTo(3 + k), "each keeps its own substeps");
                var a = together[k].Simulation.System;
                var b = alone[k].System;
                for (int i = 0; i < a.ParticleCount; i++)
                {
                    Assert.That(a.Positions[i], Is.EqualTo(b.Positions[i]), $"body {k} particle {i} position");
                    Assert.That(a.Velocities[i], Is.EqualTo(b.Velocities[i]), $"body {k} particle {i} velocity");
                }
            }
        }

        /// <summary>
        /// Two 1 kg balls of radius 0.1 m in different systems (one with its origin 1 km away) approach head on at 2 m/s
        /// each: without contacts they would pass through each other within half a second. With them, the centres never
        /// come closer than the sum of radii, total momentum stays 0, and they stop where they touch: a PBD contact
        /// without restitution is perfectly inelastic (equal masses, opposite velocities: both end at rest).
        /// </summary>
        [Test]
        public void BallsInDifferentSystemsCollideWithoutPassingThroughAndConserveMomentum()
        {
            var a = Ball(new float3(-0.5f, 0f, 0f), new float3(2f, 0f, 0f));
            var b = Ball(new float3(0.5f, 0f, 0f), new float3(-2f, 0f, 0f), origin: new double3(1000.0, 0.0, 0.0));
            var members = new List<WorldMember> { Member(a), Member(b) };
            float closest = float.PositiveInfinity;
            bool touched = false;
            for (int frame = 0; frame < 60; frame++)
            {
                m_World.Step(members, 1f / 60f, m_Steps);
                touched |= m_World.LastContactPairs > 0;
                double3 pa = a.System.WorldPosition(0), pb = b.System.WorldPosition(0);
                closest = math.min(closest, (float)(pb.x - pa.x));
                float3 p = a.Velocity(0) + b.Velocity(0);
                Assert.That(math.length(p), Is.LessThan(1e-3f), $"frame {frame}: total momentum (kg m/s)");
            }
            Assert.That(touched, Is.True, "the pair was a contact candidate");
            Assert.That(closest, Is.GreaterThan(0.2f - 1e-4f), "never closer than r_a + r_b");
            Assert.That(math.abs(a.Velocity(0).x) + math.abs(b.Velocity(0).x), Is.LessThan(1e-3f), "both at rest after the inelastic contact");
        }

        [Test]
        public void MembersWhoseLayersExcludeEachOtherPassThrough()
        {
            var a = Ball(new float3(-0.5f, 0f, 0f), new float3(2f, 0f, 0f));
            var b = Ball(new float3(0.5f, 0f, 0f), new float3(-2f, 0f, 0f));
            var members = new List<WorldMember> { Member(a, layer: 3, mask: ~(1 << 4)), Member(b, layer: 4) };
            for (int frame = 0; frame < 30; frame++) m_World.Step(members, 1f / 60f, m_Steps);
            Assert.That(m_World.LastBodyPairs, Is.EqualTo(0));
            Assert.That(b.System.WorldPosition(0).x, Is.LessThan(a.System.WorldPosition(0).x), "they crossed: a's mask leaves out b's layer");
        }

        [Test]
        public void TheIslandSearchFindsExactlyThePairsWithinReachAmongManyBodies()
        {
            // 300 balls in a 6 m box, some in frames 1 km away, with radii and speeds of their own: the members in contact are
            // the pairs whose bounds, grown by their closing reach ((v_a + v_b) dt + the larger radius), overlap.
            var random = new System.Random(15);
            var members = new List<WorldMember>();
            const float dt = 1f / 60f;
            for (int k = 0; k < 300; k++)
            {
                var x = new float3((float)random.NextDouble(), (float)random.NextDouble(), (float)random.NextDouble()) * 6f;
                var v = new float3((float)random.NextDouble() - 0.5f, (float)random.NextDouble() - 0.5f, (float)random.NextDouble() - 0.5f) * 20f;
                double3 origin = k % 3 == 0 ? new double3(1000.0, 0.0, 0.0) : double3.zero;
                members.Add(Member(Ball(x + (float3)origin, v, origin: origin), radius: 0.02f + 0.1f * (float)random.NextDouble()));
            }
            var expected = new List<int2>();
            var bounds = new WorldBounds[members.Count];
            var speeds = new float[members.Count];
            for (int k = 0; k < members.Count; k++)
            {
                var sys = members[k].Simulation.System;
                bounds[k] = SleepPolicy.Bounds(sys.Positions.AsReadOnly(), sys.Radii.AsReadOnly(), members[k].DefaultRadius, sys.Origin);
                speeds[k] = SleepPolicy.MaxSpeed(sys.Velocities.AsReadOnly());
            }
            for (int a = 0; a < members.Count; a++)
                for (int b = a + 1; b < members.Count; b++)
                    if (SleepPolicy.Near(bounds[a], bounds[b], (speeds[a] + speeds[b]) * dt + math.max(members[a].DefaultRadius, members[b].DefaultRadius)))
                        expected.Add(new int2(a, b)); // in the order contacts are projected in: by a, then b
            m_World.Step(members, dt, m_Steps);
            Assert.That(expected.Count, Is.GreaterThan(20), "the box is crowded enough to test");
            var found = new List<int2>();
            for (int k = 0; k < m_World.LastBodyPairs; k++) found.Add(m_World.LastBodyPair(k));
            Assert.That(found, Is.EqualTo(expected));
        }

        [Test]
        public void BodiesAboutToMeetStepTogetherWithTheLargerSubstepCount()
        {
            var a = Ball(new float3(-0.11f, 0f, 0f), new float3(1f, 0f, 0f), substeps: 2);
            var b = Ball(new float3(0.11f, 0f, 0f), new float3(-1f, 0f, 0f), substeps: 10);
            var far = Ball(new float3(50f, 0f, 0f), float3.zero, substeps: 3);
            var members = new List<WorldMember> { Member(a), Member(b), Member(far) };
            m_World.Step(members, 1f / 60f, m_Steps);
            Assert.That(m_World.LastBodyPairs, Is.EqualTo(1));
            Assert.That(m_Steps[0].Substeps, Is.EqualTo(10), "a steps with b's substeps");
            Assert.That(m_Steps[1].Substeps, Is.EqualTo(10));
            Assert.That(m_Steps[2].Substeps, Is.EqualTo(3), "a body apart keeps its own");
            Assert.That(a.Frame, Is.EqualTo(1));
        }

        /// <summary>A solver whose scheduling fails while <see cref="Throw"/> is set (a stand-in for a bad collider or a held array).</summary>
        sealed class FailingSolver : IConstraintSolver
        {
            public bool Throw = true, ThrowAtEnd;
            public void BeginFrame(VerletParticleSystem system, float frameDt) { }
            public JobHandle Schedule(VerletParticleSystem system, in SubstepContext context, JobHandle dependsOn) =>
                Throw ? throw new InvalidOperationException("scheduling failed") : dependsOn;
            public JobHandle ScheduleVelocityPass(VerletParticleSystem system, in SubstepContext context, JobHandle dependsOn) => dependsOn;
            public void EndFrame(VerletParticleSystem system, float frameDt)
            {
                if (ThrowAtEnd) throw new InvalidOperationException("end of frame failed");
            }
        }

        [Test]
        public void WhenALaterBodyFailsToScheduleTheBodiesScheduledWholeEndTheirFrame()
        {
            var a = Ball(new float3(-0.11f, 0f, 0f), new float3(1f, 0f, 0f)); // an island, scheduled first
            var b = Ball(new float3(0.11f, 0f, 0f), new float3(-1f, 0f, 0f));
            var c = Ball(new float3(50f, 0f, 0f), float3.zero);               // alone, scheduled last
            c.AddConstraintSolver(new FailingSolver());
            var members = new List<WorldMember> { Member(a), Member(b), Member(c) };
            Assert.Throws<InvalidOperationException>(() => m_World.Step(members, 1f / 60f, m_Steps));
            Assert.That(a.Frame, Is.EqualTo(1), "a's jobs ran whole: its frame is ended (time advanced, forces cleared)");
            Assert.That(b.Frame, Is.EqualTo(1));
            Assert.That(c.Frame, Is.EqualTo(0), "c's frame was cancelled");
            Assert.That(m_Steps[2].Substeps, Is.EqualTo(0), "its step left default");
            Assert.That(a.IsStepping || b.IsStepping || c.IsStepping, Is.False);
        }

        /// <summary>Three balls at rest 10 m apart: three islands, stepped in this order.</summary>
        (SoftbodySimulation, SoftbodySimulation, SoftbodySimulation) ThreeBallsApart() =>
            (Ball(new float3(0f, 0f, 0f), float3.zero), Ball(new float3(10f, 0f, 0f), float3.zero), Ball(new float3(20f, 0f, 0f), float3.zero));

        [Test]
        public void ABodyThatCannotBeginItsFrameCancelsItsIslandOnly()
        {
            var (a, b, c) = ThreeBallsApart();
            b.BeginStep(1f / 60f); // a frame already begun: the world's BeginStep throws for b
            var members = new List<WorldMember> { Member(a), Member(b), Member(c) };
            var e = Assert.Throws<InvalidOperationException>(() => m_World.Step(members, 1f / 60f, m_Steps));
            StringAssert.Contains("BeginStep was called twice", e.Message);
            Assert.That(new[] { a.Frame, b.Frame, c.Frame }, Is.EqualTo(new[] { 1, 0, 1 }), "the bodies before and after b stepped");
            Assert.That(m_Steps[1].Substeps, Is.EqualTo(0), "b's step is left default");
            Assert.That(m_Steps[0].Substeps * m_Steps[2].Substeps, Is.GreaterThan(0));
            Assert.That(a.IsStepping || b.IsStepping || c.IsStepping, Is.False);
        }

        [Test]
        public void TwoIslandsFailingInOneStepAreBothReported()
        {
            var (a, b, c) = ThreeBallsApart();
            a.AddConstraintSolver(new FailingSolver());
            c.BeginStep(1f / 60f); // the world's BeginStep throws for c
            var members = new List<WorldMember> { Member(a), Member(b), Member(c) };
            var e = Assert.Throws<AggregateException>(() => m_World.Step(members, 1f / 60f, m_Steps));
            Assert.That(e.InnerExceptions.Count, Is.EqualTo(2));
            StringAssert.Contains("scheduling failed", e.InnerExceptions[0].Message);
            StringAssert.Contains("BeginStep was called twice", e.InnerExceptions[1].Message);
            Assert.That(new[] { a.Frame, b.Frame, c.Frame }, Is.EqualTo(new[] { 0, 1, 0 }), "b, between them, stepped");
        }

        [Test]
        public void AFailureAtTheEndOfOneBodysFrameStillEndsEveryOtherFrame()
        {
            var a = Ball(new float3(0f, 0f, 0f), float3.zero);
            var b = Ball(new float3(10f, 0f, 0f), float3.zero);
            a.AddConstraintSolver(new FailingSolver { Throw = false, ThrowAtEnd = true });
            var members = new List<WorldMember> { Member(a), Member(b) };
            Assert.Throws<InvalidOperationException>(() => m_World.Step(members, 1f / 60f, m_Steps));
            Assert.That(b.IsStepping, Is.False, "b's frame was ended although a's threw first");
            Assert.That(b.Frame, Is.EqualTo(1));
            Assert.That(a.IsStepping, Is.False);
            Assert.That(m_Steps[0].Substeps, Is.GreaterThan(0), "a's substeps were committed before its EndFrame threw: it stepped");
            Assert.That(m_Steps[1].Substeps, Is.GreaterThan(0));
        }

        [Test]
        public void AFailureWhileSchedulingCancelsItsIslandOnlyAndLeavesItReadyToStepAgain()
        {
            var a = Ball(new float3(-0.11f, 0f, 0f), new float3(1f, 0f, 0f)); // a and b in contact: an island
            var b = Ball(new float3(0.11f, 0f, 0f), new float3(-1f, 0f, 0f));
            var c = Ball(new float3(50f, 0f, 0f), float3.zero);
            var failing = new FailingSolver();
            b.AddConstraintSolver(failing);
            var members = new List<WorldMember> { Member(a), Member(b), Member(c) };
            Assert.Throws<InvalidOperationException>(() => m_World.Step(members, 1f / 60f, m_Steps));
            foreach (var sim in new[] { a, b, c })
            {
                Assert.That(sim.IsStepping, Is.False, "no frame left begun");
                Assert.That(math.all(math.isfinite(sim.System.Positions[0])), Is.True, "its arrays are the main thread's again (jobs completed)");
            }
            Assert.That(a.Frame + b.Frame, Is.EqualTo(0), "the failing island's frames are cancelled");
            Assert.That(m_Steps[0].Substeps + m_Steps[1].Substeps, Is.EqualTo(0), "their steps left default");
            Assert.That(c.Frame, Is.EqualTo(1), "the island after it steps");
            Assert.That(m_Steps[2].Substeps, Is.GreaterThan(0));
            failing.Throw = false;
            m_World.Step(members, 1f / 60f, m_Steps);
            Assert.That(new[] { a.Frame, b.Frame, c.Frame }, Is.EqualTo(new[] { 1, 1, 2 }), "each steps again");

            var alone = Ball(float3.zero, float3.zero);
            var failingAlone = new FailingSolver();
            alone.AddConstraintSolver(failingAlone);
            Assert.Throws<InvalidOperationException>(() => alone.Step(1f / 60f));
            Assert.That(alone.IsStepping, Is.False, "Step alone cancels its frame too");
            failingAlone.Throw = false;
            alone.Step(1f / 60f);
            Assert.That(alone.Frame, Is.EqualTo(1));
        }

        [Test]
        public void AHeavyBallPushesALightOneAsMomentumRequires()
        {
            // 9 kg at 1 m/s into 1 kg at rest: after a perfectly inelastic contact both move at 0.9 m/s (m v conserved).
            var heavy = Ball(new float3(-0.3f, 0f, 0f), new float3(1f, 0f, 0f), mass: 9f);
            var light = Ball(new float3(0f, 0f, 0f), float3.zero, mass: 1f);
            var members = new List<WorldMember> { Member(heavy), Member(light) };
            for (int frame = 0; frame < 30; frame++) m_World.Step(members, 1f / 60f, m_Steps);
            float momentum = 9f * heavy.Velocity(0).x + 1f * light.Velocity(0).x;
            Assert.That(momentum, Is.EqualTo(9f).Within(1e-3f), "m v conserved");
            Assert.That(light.Velocity(0).x, Is.GreaterThanOrEqualTo(0.9f - 1e-3f), "the light ball moves at least at the common velocity");
            Assert.That(light.System.WorldPosition(0).x - heavy.System.WorldPosition(0).x, Is.GreaterThan(0.2f - 0.01f), "no overlap");
        }
    }
}
