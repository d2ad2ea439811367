using System;
using NUnit.Framework;
using OpenPbd.Constraints;
using OpenPbd.Dynamics;
using OpenPbd.Solver;
using Unity.Jobs.LowLevel.Unsafe;
using Unity.Mathematics;

namespace OpenPbd.Editor.Tests.Solver
{
    /// <summary>
    /// The lane kernel (four sticks per call, DistanceConstraint.SolveXpbd(in StickLanes)) against the scalar formula it
    /// vectorises, bit for bit: random sticks, masked tails, pinned particles (w = 0), zero-length sticks, rigid and damped
    /// sticks, and every kind; then colored sweeps that must not depend on the scheduling or the thread count.
    /// </summary>
    public class StickLaneTests
    {
        const float InvH = 1200f;

        struct Case
        {
            public float3 Dxa, Dxb, Offset;
            public float Wa, Wb, Rest, Compliance, Damping, Lambda;
            public StickKind Kind;
        }

        static Case RandomCase(System.Random r)
        {
            float F(double scale) => (float)((r.NextDouble() - 0.5) * scale);
            var c = new Case
            {
                Dxa = new float3(F(1e-3), F(1e-3), F(1e-3)),
                Dxb = new float3(F(1e-3), F(1e-3), F(1e-3)),
                Offset = new float3(F(0.04), F(0.04), F(0.04)),
                Wa = r.Next(4) == 0 ? 0f : (float)(0.1 + r.NextDouble() * 10),
                Wb = r.Next(4) == 0 ? 0f : (float)(0.1 + r.NextDouble() * 10),
                Rest = (float)(r.NextDouble() * 0.03),
                Compliance = r.Next(3) == 0 ? 0f : (float)Math.Pow(10, -r.Next(3, 9)),
                Damping = r.Next(2) == 0 ? 0f : (float)(r.NextDouble() * 5),
                Lambda = F(1e-4),
                Kind = (StickKind)r.Next(4),
            };
            int special = r.Next(8);
            if (special == 0) { c.Offset = float3.zero; c.Dxa = c.Dxb = new float3(1e-4f, 0f, 0f); } // zero length
            if (special == 1) c.Wa = c.Wb = 0f; // both pinned: nothing can move
            if (special == 2) c.Rest = math.length(c.Offset + c.Dxa - c.Dxb); // at rest length
            return c;
        }

        static StickCorrection Scalar(Case c) =>
            DistanceConstraint.SolveXpbd(c.Dxa, c.Dxb, c.Offset, c.Wa, c.Wb, c.Rest, c.Compliance, c.Damping, c.Kind, InvH, c.Lambda);

        static StickLanes Pack(Case[] cases, int used)
        {
            Case L(int i) => cases[i < used ? i : 0];
            bool Is(int i, StickKind kind) => i < used && cases[i].Kind == kind;
            return new StickLanes
            {
                DxaX = new float4(L(0).Dxa.x, L(1).Dxa.x, L(2).Dxa.x, L(3).Dxa.x),
                DxaY = new float4(L(0).Dxa.y, L(1).Dxa.y, L(2).Dxa.y, L(3).Dxa.y),
                DxaZ = new float4(L(0).Dxa.z, L(1).Dxa.z, L(2).Dxa.z, L(3).Dxa.z),
                DxbX = new float4(L(0).Dxb.x, L(1).Dxb.x, L(2).Dxb.x, L(3).Dxb.x),
                DxbY = new float4(L(0).Dxb.y, L(1).Dxb.y, L(2).Dxb.y, L(3).Dxb.y),
                DxbZ = new float4(L(0).Dxb.z, L(1).Dxb.z, L(2).Dxb.z, L(3).Dxb.z),
                OffsetX = new float4(L(0).Offset.x, L(1).Offset.x, L(2).Offset.x, L(3).Offset.x),
                OffsetY = new float4(L(0).Offset.y, L(1).Offset.y, L(2).Offset.y, L(3).Offset.y),
                OffsetZ = new float4(L(0).Offset.z, L(1).Offset.z, L(2).Offset.z, L(3).Offset.z),
                Wa = new float4(L(0).Wa, L(1).Wa, L(2).Wa, L(3).Wa),
                Wb = new float4(L(0).Wb, L(1).Wb, L(2).Wb, L(3).Wb),
                RestLength = new float4(L(0).Rest, L(1).Rest, L(2).Rest, L(3).Rest),
                Compliance = new float4(L(0).Compliance, L(1).Compliance, L(2).Compliance, L(3).Compliance),
                Damping = new float4(L(0).Damping, L(1).Damping, L(2).Damping, L(3).Damping),
                Lambda = new float4(L(0).Lambda, L(1).Lambda, L(2).Lambda, L(3).Lambda),
                Bilateral = new bool4(Is(0, StickKind.Bilateral), Is(1, StickKind.Bilateral), Is(2, StickKind.Bilateral), Is(3, StickKind.Bilateral)),
                TensionOnly = new bool4(Is(0, StickKind.TensionOnly), Is(1, StickKind.TensionOnly), Is(2, StickKind.TensionOnly), Is(3, StickKind.TensionOnly)),
                CompressionOnly = new bool4(Is(0, StickKind.CompressionOnly), Is(1, StickKind.CompressionOnly), Is(2, StickKind.CompressionOnly), Is(3, StickKind.CompressionOnly)),
            };
        }

        [Test]
        public void LaneKernelEqualsTheScalarFormulaBitForBitOnRandomSticks()
        {
            var r = new System.Random(2016);
            int skipped = 0, acted = 0;
            for (int n = 0; n < 4000; n++)
            {
                var cases = new[] { RandomCase(r), RandomCase(r), RandomCase(r), RandomCase(r) };
                int used = 1 + n % 4; // full groups and masked tails of 1 to 3 lanes
                StickLaneCorrection k = DistanceConstraint.SolveXpbd(Pack(cases, used), InvH);
                for (int i = 0; i < 4; i++)
                {
                    StickCorrection expected = i < used ? Scalar(cases[i]) : StickCorrection.None;
                    BitAssert.SameBits(expected.DeltaLambda, k.DeltaLambda[i], $"group {n} lane {i} delta-lambda");
                    BitAssert.SameBits(expected.Direction, new float3(k.DirectionX[i], k.DirectionY[i], k.DirectionZ[i]), $"group {n} lane {i} n");
                    if (i < used) { if (expected.DeltaLambda == 0f) skipped++; else acted++; }
                }
            }
            Assert.That(skipped, Is.GreaterThan(1000), "the cases include many skipped sticks");
            Assert.That(acted, Is.GreaterThan(1000), "and many acting ones");
        }

        [Test]
        public void LaneKernelSkipsExactlyWhereTheScalarKernelDoes()
        {
            var stretched = new Case { Offset = new float3(0.012f, 0f, 0f), Wa = 1f, Wb = 1f, Rest = 0.01f, Compliance = 1e-6f };
            var compressed = stretched;
            compressed.Offset = new float3(0.008f, 0f, 0f);
            var cases = new Case[16];
            cases[0] = stretched; cases[0].Kind = StickKind.TensionOnly;           // acts
            cases[1] = compressed; cases[1].Kind = StickKind.TensionOnly;          // slack rope: skipped
            cases[2] = compressed; cases[2].Kind = StickKind.CompressionOnly;      // acts
            cases[3] = stretched; cases[3].Kind = StickKind.CompressionOnly;       // skipped
            cases[4] = stretched; cases[4].Kind = StickKind.Broken;                // skipped
            cases[5] = stretched; cases[5].Offset = float3.zero;                   // zero length: skipped, not NaN
            cases[6] = stretched; cases[6].Wa = cases[6].Wb = 0f; cases[6].Compliance = 0f; // both pinned, rigid: skipped
            cases[7] = stretched; cases[7].Wa = 0f;                                // a pinned: b alone moves
            var lanesA = Pack(new[] { cases[0], cases[1], cases[2], cases[3] }, 4);
            var lanesB = Pack(new[] { cases[4], cases[5], cases[6], cases[7] }, 4);
            StickLaneCorrection a = DistanceConstraint.SolveXpbd(lanesA, InvH), b = DistanceConstraint.SolveXpbd(lanesB, InvH);
            Assert.That(a.DeltaLambda.x, Is.LessThan(0f), "stretched rope pulls");
            Assert.That(a.DeltaLambda.y, Is.EqualTo(0f));
            Assert.That(a.DeltaLambda.z, Is.GreaterThan(0f), "compressed support pushes");
            Assert.That(a.DeltaLambda.w, Is.EqualTo(0f));
            Assert.That(b.DeltaLambda.x, Is.EqualTo(0f));
            Assert.That(b.DeltaLambda.y == 0f && b.DirectionX.y == 0f && !math.isnan(b.DirectionX.y), Is.True, "zero-length stick skipped");
            Assert.That(b.DeltaLambda.z, Is.EqualTo(0f));
            // XPBD with wa = 0: delta-lambda = -C / (wb + alpha / h^2).
            float expected = -0.002f / (1f + 1e-6f * InvH * InvH);
            Assert.That(b.DeltaLambda.w, Is.EqualTo(expected).Within(1e-6f * math.abs(expected)));
            for (int i = 0; i < 4; i++)
            {
                BitAssert.SameBits(Scalar(cases[i]).DeltaLambda, a.DeltaLambda[i], $"case {i}");
                BitAssert.SameBits(Scalar(cases[4 + i]).DeltaLambda, b.DeltaLambda[i], $"case {4 + i}");
            }
        }

        /// <summary>A random particle graph whose sticks are coloured, with a few PBD and damper sticks mixed in.</summary>
        static VerletParticleSystem RandomSystem(int seed, int particles, int sticks)
        {
            var r = new System.Random(seed);
            var ps = new Particle[particles];
            for (int i = 0; i < particles; i++)
                ps[i] = Bodies.At(new float3((float)r.NextDouble(), (float)r.NextDouble(), (float)r.NextDouble()) * 0.1f, (float)(0.5 + r.NextDouble()));
            var ss = new Stick[sticks];
            for (int s = 0; s < sticks; s++)
            {
                int a = r.Next(particles), b = (a + 1 + r.Next(particles - 1)) % particles;
                float rest = math.distance(ps[a].Position, ps[b].Position) * (float)(0.9 + 0.2 * r.NextDouble());
                int kind = r.Next(10);
                ss[s] = kind == 0 ? Bodies.Pbd(a, b, rest, 0.5f)
                    : kind == 1 ? new Stick { A = a, B = b, Damping = 0.3f, Model = StickModel.Damper, Stiffness = 1f }
                    : Bodies.Xpbd(a, b, r.Next(20) == 0 ? 0f : rest, r.Next(3) == 0 ? 0f : 1e-6f, r.Next(2) == 0 ? 0f : 0.5f, (StickKind)r.Next(4));
            }
            var pins = new[] { new Pin { Particle = 0, Anchor = ps[0].Position }, new Pin { Particle = 3, Anchor = ps[3].Position } };
            var system = new VerletParticleSystem(ps, ss, pins);
            for (int i = 0; i < particles; i++) system.Displacements[i] = new float3((float)r.NextDouble(), (float)r.NextDouble(), (float)r.NextDouble()) * 1e-3f;
            for (int s = 0; s < sticks; s++) system.Lambdas[s] = (float)(r.NextDouble() * 1e-5);
            return system;
        }

        static readonly SubstepContext Context = new SubstepContext { H = 1f / InvH, InvH = InvH, HPrevious = 1f / InvH, Iterations = 1 };

        [Test]
        public void LaneBatchesMatchTheScalarKernelIncludingMixedModelsAndTails()
        {
            using var lanes = RandomSystem(7, 40, 150);
            using var scalar = RandomSystem(7, 40, 150);
            lanes.OrderSticks(SolverMode.Colored);
            scalar.OrderSticks(SolverMode.Colored);
            for (int b = 0; b < lanes.BatchCount; b++)
            {
                int start = lanes.BatchStart(b), end = lanes.BatchStart(b + 1);
                bool sequential = b == lanes.BatchCount - 1 && lanes.LastBatchIsSequential;
                Assert.That(sequential, Is.False, "40 particles need fewer than 64 colours");
                StickLaneProjection.ProjectBatch(start, end, lanes.Positions, lanes.Displacements, lanes.InverseMasses, lanes.Sticks, lanes.Lambdas, Context);
                for (int slot = start; slot < end; slot++)
                    StickProjection.Project(slot, scalar.Positions, scalar.Displacements, scalar.InverseMasses, scalar.Sticks, scalar.Lambdas, Context);
                for (int i = 0; i < lanes.ParticleCount; i++) BitAssert.SameBits(scalar.Displacements[i], lanes.Displacements[i], $"batch {b} particle {i}");
                for (int s = 0; s < lanes.StickCount; s++) BitAssert.SameBits(scalar.Lambdas[s], lanes.Lambdas[s], $"batch {b} slot {s} lambda");
            }
            int tails = 0;
            for (int b = 0; b < lanes.BatchCount; b++) if ((lanes.BatchStart(b + 1) - lanes.BatchStart(b)) % 4 != 0) tails++;
            Assert.That(tails, Is.GreaterThan(0), "some batches end in a masked tail");
        }

        [Test]
        public void AMaskedTailWritesOnlyItsOwnSticks()
        {
            using var system = RandomSystem(11, 40, 150);
            system.OrderSticks(SolverMode.Colored);
            var before = system.Displacements.ToArray();
            var lambdas = system.Lambdas.ToArray();
            StickLaneProjection.ProjectGroup(0, 1, system.Positions, system.Displacements, system.InverseMasses, system.Sticks, system.Lambdas, Context);
            Stick s = system.Sticks[0];
            for (int i = 0; i < system.ParticleCount; i++)
                if (i != s.A && i != s.B) BitAssert.SameBits(before[i], system.Displacements[i], $"particle {i} untouched");
            for (int slot = 1; slot < system.StickCount; slot++) BitAssert.SameBits(lambdas[slot], system.Lambdas[slot], $"slot {slot} untouched");
        }

        [Test]
        public void ColoringPutsEachBatchsXpbdSticksFirst()
        {
            using var system = RandomSystem(5, 40, 150);
            system.OrderSticks(SolverMode.Colored);
            for (int b = 0; b < system.BatchCount; b++)
            {
                bool other = false;
                for (int slot = system.BatchStart(b); slot < system.BatchStart(b + 1); slot++)
                {
                    bool xpbd = system.Sticks[slot].Model == StickModel.Xpbd;
                    Assert.That(!(other && xpbd), Is.True, $"batch {b} slot {slot}: an XPBD stick after another model");
                    other |= !xpbd;
                }
            }
        }

        static float3[] RunCloth(int workers, StickScheduling scheduling)
        {
            int saved = JobsUtility.JobWorkerCount;
            JobsUtility.JobWorkerCount = workers;
            try
            {
                var s = Bodies.Settings(1f / 60f, 4, 2, new float3(0f, -9.81f, 0f));
                s.Mode = SolverMode.Colored;
                using var sim = new SoftbodySimulation(Bodies.Cloth(48, 0.02f, 1e-6f), s);
                sim.GetConstraintSolver<StickSolver>().Scheduling = scheduling;
                for (int f = 0; f < 20; f++) sim.Step();
                int split = 0;
                for (int b = 0; b < sim.System.BatchCount; b++)
                    if (sim.System.BatchStart(b + 1) - sim.System.BatchStart(b) > 2 * StickSolver.SticksPerJobIndex) split++;
                Assert.That(split, Is.GreaterThan(0), "a colour batch spans several job indices");
                return sim.System.Positions.ToArray();
            }
            finally { JobsUtility.JobWorkerCount = saved; }
        }

        [Test]
        public void ColoredSweepsAreBitIdenticalWhateverTheSchedulingAndThreads()
        {
            float3[] reference = RunCloth(0, StickScheduling.OneJob);
            foreach (var (workers, scheduling) in new[] { (0, StickScheduling.JobPerBatch), (JobsUtility.JobWorkerMaximumCount, StickScheduling.JobPerBatch), (JobsUtility.JobWorkerMaximumCount, StickScheduling.Auto) })
            {
                float3[] other = RunCloth(workers, scheduling);
                for (int i = 0; i < reference.Length; i++) BitAssert.SameBits(reference[i], other[i], $"{workers} workers, {scheduling}: particle {i}");
            }
            Assert.That(reference[reference.Length - 1].y, Is.LessThan(-0.01f), "the cloth fell");
        }

        [Test]
        public void AutoSchedulingRunsSmallSystemsAsOneJob()
        {
            Assert.That(StickSolver.UsesOneJob(StickScheduling.Auto, StickSolver.OneJobBelowSticks - 1, 1), Is.True);
            Assert.That(StickSolver.UsesOneJob(StickScheduling.Auto, StickSolver.OneJobBelowSticks, 1), Is.False);
            Assert.That(StickSolver.UsesOneJob(StickScheduling.Auto, 1 << 20, 0), Is.True, "no workers: nothing to share");
            Assert.That(StickSolver.UsesOneJob(StickScheduling.JobPerBatch, 10, 1), Is.False);
        }
    }
}
