using System.Collections.Generic;
using NUnit.Framework;
using OpenPbd.Collision;
using OpenPbd.Constraints;
using OpenPbd.Dynamics;
using OpenPbd.Solver;
using Unity.Jobs;
using Unity.Jobs.LowLevel.Unsafe;
using Unity.Mathematics;

namespace OpenPbd.Editor.Tests.Solver
{
    /// <summary>A small body's frame as one job (<see cref="StepFrameJob"/>) against the same frame scheduled phase by phase.</summary>
    public class StepFrameJobTests
    {
        /// <summary>
        /// A 6 x 6 cloth, row 0 pinned, a heavy corner hanging from sticks that yield and break, XPBD and PBD sticks, damping
        /// and drag: every path of the frame job.
        /// </summary>
        static SoftbodySimulation Cloth(SolverMode mode)
        {
            const int g = 6;
            const float spacing = 0.1f;
            var particles = new List<Particle>();
            var sticks = new List<Stick>();
            var limits = new List<StickLimit>();
            var pins = new List<Pin>();
            for (int k = 0; k < g * g; k++)
            {
                var p = new float3(spacing * (k % g), 0.001f * (k % 3), spacing * (k / g));
                particles.Add(Bodies.At(p, k == g * g - 1 ? 40f : 0.1f));
                if (k < g) pins.Add(new Pin { Particle = k, Anchor = p });
            }
            for (int k = 0; k < g * g; k++)
            {
                int i = k % g, j = k / g;
                if (i < g - 1) sticks.Add(k % 2 == 0 ? Bodies.Xpbd(k, k + 1, spacing, 1e-5f, 0.01f) : Bodies.Pbd(k, k + 1, spacing, 0.8f));
                if (j < g - 1) sticks.Add(Bodies.Xpbd(k, k + g, spacing, 1e-6f));
            }
            foreach (var s in sticks) // the sticks at the heavy corner break, those of the rows above it yield
                limits.Add(s.B == g * g - 1 ? new StickLimit { DeformForce = float.PositiveInfinity, BreakForce = 5f }
                    : s.A / g >= g - 3 ? new StickLimit { DeformForce = 2f, BreakForce = float.PositiveInfinity } : StickLimit.None);
            var settings = Bodies.Settings(1f / 60f, 3, 4, new float3(0f, -9.81f, 0f));
            settings.Mode = mode;
            settings.Drag = 0.2f;
            return new SoftbodySimulation(new VerletParticleSystem(particles, sticks, pins, limits), settings);
        }

        static readonly float[] FrameLengths = { 1f / 60f, 1f / 30f, 1f / 90f, 1f / 60f };

        /// <summary>Frames of varying length with a force on one particle, each scheduled whole or phase by phase.</summary>
        static void Run(SoftbodySimulation sim, bool asOneJob, int frames)
        {
            for (int f = 0; f < frames; f++)
            {
                sim.System.Forces[7] = new float3(3f * math.sin(f), 0f, 1f);
                sim.BeginStep(FrameLengths[f % FrameLengths.Length]);
                Assert.That(sim.StepsFrameAsOneJob, Is.True, "a 36-particle body with no other solver fits one job");
                JobHandle handle = default;
                int fused = sim.FramesAsOneJob;
                if (asOneJob) handle = sim.ScheduleSubsteps(handle);
                else while (sim.ScheduledSubsteps < sim.CurrentStep.Substeps) handle = sim.ScheduleSubstep(handle);
                Assert.That(sim.FramesAsOneJob, Is.EqualTo(asOneJob ? fused + 1 : fused), asOneJob ? "scheduled as one job" : "scheduled phase by phase");
                handle.Complete();
                sim.EndStep();
            }
        }

        [TestCase(SolverMode.Sequential)]
        [TestCase(SolverMode.Colored)]
        public void TheFrameAsOneJobIsBitIdenticalToItsPhases(SolverMode mode)
        {
            using var phases = Cloth(mode);
            using var whole = Cloth(mode);
            var broken = new List<int>[] { new List<int>(), new List<int>() };
            phases.StickBroken += broken[0].Add;
            whole.StickBroken += broken[1].Add;
            Run(phases, false, 60);
            Run(whole, true, 60);
            for (int i = 0; i < phases.System.ParticleCount; i++)
            {
                BitAssert.SameBits(phases.System.Positions[i], whole.System.Positions[i], $"position {i}");
                BitAssert.SameBits(phases.System.Velocities[i], whole.System.Velocities[i], $"velocity {i}");
            }
            for (int slot = 0; slot < phases.System.StickCount; slot++)
            {
                Stick a = phases.System.Sticks[slot], b = whole.System.Sticks[slot];
                Assert.That(b.Kind, Is.EqualTo(a.Kind), $"stick slot {slot}");
                BitAssert.SameBits(a.RestLength, b.RestLength, $"stick slot {slot} rest length");
                BitAssert.SameBits(phases.System.Lambdas[slot], whole.System.Lambdas[slot], $"stick slot {slot} multiplier");
            }
            Assert.That(broken[1], Is.EqualTo(broken[0]), "the same sticks broke in the same order");
            Assert.That(broken[0], Is.Not.Empty, "the heavy corner broke sticks: the yield pass ran");
            Assert.That(phases.System.Sticks[phases.System.StickSlot(0)].RestLength, Is.EqualTo(0.1f), "a stick without limits kept its length");
            bool yielded = false;
            for (int slot = 0; slot < phases.System.StickCount; slot++)
                yielded |= phases.System.Sticks[slot].Kind != StickKind.Broken && phases.System.Sticks[slot].RestLength > 0.1001f;
            Assert.That(yielded, Is.True, "sticks above the corner yielded");
            Assert.That(whole.PreviousSubstep, Is.EqualTo(phases.PreviousSubstep));
            Assert.That(whole.Time, Is.EqualTo(phases.Time));
            Assert.That(phases.System.Positions[35].y, Is.LessThan(-0.05f), "the corner fell");
        }

        [TestCase(true)]
        [TestCase(false)]
        public void TheStepsBoundsAndSpeedAreWhatTheMainThreadWouldCompute(bool asOneJob)
        {
            using var sim = Cloth(SolverMode.Colored);
            WorldBounds start = SleepPolicy.Bounds(sim.System.Positions.AsReadOnly(), sim.System.Radii.AsReadOnly(), 0f, sim.System.Origin);
            BitAssert.SameBits(start.Min, sim.StepBounds.Min, "before any step: min");
            BitAssert.SameBits(start.Max, sim.StepBounds.Max, "before any step: max");
            for (int i = 0; i < sim.System.ParticleCount; i++) sim.System.Radii[i] = i % 4 == 0 ? 0.05f : 0f; // some above the default radius
            sim.BoundsRadius = 0.02f;
            for (int f = 0; f < 20; f++)
            {
                sim.System.Forces[7] = new float3(3f * math.sin(f), 0f, 1f);
                sim.BeginStep(FrameLengths[f % FrameLengths.Length]);
                JobHandle handle = default;
                if (asOneJob) handle = sim.ScheduleSubsteps(handle);
                else while (sim.ScheduledSubsteps < sim.CurrentStep.Substeps) handle = sim.ScheduleSubstep(handle);
                handle.Complete();
                sim.EndStep();
                WorldBounds expected = SleepPolicy.Bounds(sim.System.Positions.AsReadOnly(), sim.System.Radii.AsReadOnly(), 0.02f, sim.System.Origin);
                BitAssert.SameBits(expected.Min, sim.StepBounds.Min, $"frame {f}: min");
                BitAssert.SameBits(expected.Max, sim.StepBounds.Max, $"frame {f}: max");
                BitAssert.SameBits(SleepPolicy.MaxSpeed(sim.System.Velocities.AsReadOnly()), sim.StepMaxSpeed, $"frame {f}: max speed");
            }
            Assert.That(sim.FramesAsOneJob, Is.EqualTo(asOneJob ? 20 : 0), asOneJob ? "as one job" : "phase by phase");
            Assert.That(sim.StepMaxSpeed, Is.GreaterThan(0.1f), "the cloth swings");
            Assert.That(sim.StepBounds.Min.y, Is.LessThan(start.Min.y - 0.05), "the bounds followed the falling corner");
        }

        [Test]
        public void TheStepsSpeedComesAfterTheContactsVelocityPass()
        {
            // A rod dropped flat onto a bouncy ground, one substep a frame: the bounce (restitution, the contacts' velocity
            // pass) happens in a frame's last substep.
            var particles = new List<Particle>
            {
                new Particle { Position = new float3(0f, 0.3f, 0f), Mass = 1f, Radius = 0.02f },
                new Particle { Position = new float3(0.2f, 0.3f, 0f), Mass = 1f, Radius = 0.02f },
            };
            var system = new VerletParticleSystem(particles, new List<Stick> { Bodies.Xpbd(0, 1, 0.2f, 0f) }, null);
            using var sim = new SoftbodySimulation(system, Bodies.Settings(1f / 60f, 1, 2, new float3(0f, -9.81f, 0f)));
            var ground = ColliderShape.Plane(float3.zero, new float3(0f, 1f, 0f));
            ground.Restitution = 0.8f;
            using var collisions = new CollisionSolver(new[] { ground }, CollisionSettings.Default);
            sim.AddConstraintSolver(collisions);
            float rising = 0f;
            for (int f = 0; f < 40; f++)
            {
                sim.Step(1f / 60f);
                BitAssert.SameBits(SleepPolicy.MaxSpeed(sim.System.Velocities.AsReadOnly()), sim.StepMaxSpeed, $"frame {f}: max speed");
                rising = math.max(rising, sim.System.Velocities[0].y);
            }
            Assert.That(sim.FramesAsOneJob, Is.EqualTo(0), "a busy collision solver: phase by phase");
            Assert.That(rising, Is.GreaterThan(1f), "the rod bounced (it hits at about 2.4 m/s)");
        }

        [Test]
        public void TheStepsBoundsMoveWithAShiftedOrigin()
        {
            using var sim = Cloth(SolverMode.Sequential);
            sim.Step(1f / 60f);
            WorldBounds before = sim.StepBounds;
            var shift = new double3(-5000.0, 0.0, 2500.0);
            sim.ShiftOrigin(shift);
            WorldBounds expected = SleepPolicy.Bounds(sim.System.Positions.AsReadOnly(), sim.System.Radii.AsReadOnly(), 0f, sim.System.Origin);
            Near(expected.Min, sim.StepBounds.Min, "min");
            Near(expected.Max, sim.StepBounds.Max, "max");
            Near(before.Min + shift, sim.StepBounds.Min, "moved by the shift");
        }

        static void Near(double3 expected, double3 actual, string what)
        {
            Assert.That(actual.x, Is.EqualTo(expected.x).Within(1e-9), what + ".x");
            Assert.That(actual.y, Is.EqualTo(expected.y).Within(1e-9), what + ".y");
            Assert.That(actual.z, Is.EqualTo(expected.z).Within(1e-9), what + ".z");
        }

        [Test]
        public void BoundsRadiusRefusesNegativeAndNonFiniteValues()
        {
            using var sim = Cloth(SolverMode.Sequential);
            foreach (float bad in new[] { -0.01f, float.NaN, float.PositiveInfinity })
            {
                var e = Assert.Throws<System.ArgumentException>(() => sim.BoundsRadius = bad);
                StringAssert.Contains("BoundsRadius", e.Message);
            }
            Assert.That(sim.BoundsRadius, Is.EqualTo(0f), "left as it was");
        }

        /// <summary>A solver that does not say it is idle: counted as busy.</summary>
        sealed class OpaqueSolver : IConstraintSolver
        {
            public void BeginFrame(VerletParticleSystem system, float frameDt) { }
            public JobHandle Schedule(VerletParticleSystem system, in SubstepContext context, JobHandle dependsOn) => dependsOn;
            public JobHandle ScheduleVelocityPass(VerletParticleSystem system, in SubstepContext context, JobHandle dependsOn) => dependsOn;
            public void EndFrame(VerletParticleSystem system, float frameDt) { }
        }

        static bool OneJob(SoftbodySimulation sim)
        {
            sim.BeginStep(1f / 60f);
            bool one = sim.StepsFrameAsOneJob;
            int fused = sim.FramesAsOneJob;
            sim.ScheduleSubsteps(default).Complete();
            sim.EndStep();
            Assert.That(sim.FramesAsOneJob - fused, Is.EqualTo(one ? 1 : 0), "ScheduleSubsteps followed the decision");
            return one;
        }

        [Test]
        public void OnlyAFrameThatWouldRunOnOneThreadAnywayIsOneJob()
        {
            using (var sim = Cloth(SolverMode.Colored))
            {
                var springs = new AnchorSpringSolver(sim.System);
                sim.AddConstraintSolver(springs, true);
                Assert.That(OneJob(sim), Is.True, "a spring solver holding no spring is idle");
                springs.Add(3, float3.zero, 1e-3f, 0f);
                Assert.That(OneJob(sim), Is.False, "a spring to project");
                sim.AddConstraintSolver(new OpaqueSolver());
                springs.Remove(0);
                Assert.That(OneJob(sim), Is.False, "a solver that cannot say it is idle");
            }
            int workers = JobsUtility.JobWorkerCount;
            JobsUtility.JobWorkerCount = JobsUtility.JobWorkerMaximumCount;
            try
            {
                using var sim = Cloth(SolverMode.Colored);
                sim.GetConstraintSolver<StickSolver>().Scheduling = StickScheduling.JobPerBatch;
                Assert.That(OneJob(sim), JobsUtility.JobWorkerCount > 0 ? Is.False : Is.True, "a job per colour batch, shared with the workers");
                sim.GetConstraintSolver<StickSolver>().Scheduling = StickScheduling.Auto;
                Assert.That(OneJob(sim), Is.True);
            }
            finally { JobsUtility.JobWorkerCount = workers; }
            using (var big = new SoftbodySimulation(Bodies.Chain(2000, 0.01f, 0f), Bodies.Settings(1f / 60f, 2, 2, float3.zero)))
                Assert.That(OneJob(big), Is.False, "2000 particles: more than one work item per particle pass");
        }
    }
}
