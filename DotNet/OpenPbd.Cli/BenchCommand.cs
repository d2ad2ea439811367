using System;
using System.Collections.Generic;
using System.Diagnostics;
using OpenPbd.Dynamics;
using OpenPbd.Solver;
using Unity.Jobs;
using Unity.Jobs.LowLevel.Unsafe;

namespace OpenPbd.Cli
{
    /// <summary>
    /// openpbd bench: ns per stick projection on the C reference's problems, sequential (natural order, scalar kernel) and
    /// in colour batches (the lane kernel) on one thread and on all threads, with the scalar kernel on the same batches as
    /// reference and the C reference's own loop compiled by the JIT (<see cref="ReferenceLoop"/>); collision frames; skinning (<see cref="SkinBench"/>). Quick medians; DotNet/OpenPbd.Benchmarks measures the
    /// same with BenchmarkDotNet. <c>--part scaling [--plot file.png]</c> measures cloths from 1k to 1M sticks and plots ns per
    /// stick against size; <c>--part crossover</c> measures one job per sweep against a job per batch by size; <c>--part world</c>
    /// measures many bodies stepped together, alone, and mostly asleep (<see cref="WorldBench"/>); <c>--part locality</c> the same
    /// cloths with particles and sticks in natural, shuffled and re-sorted memory orders (<see cref="LocalityBench"/>).
    /// </summary>
    static class BenchCommand
    {
        public static int Run(IEnumerable<string> args)
        {
            var o = new Options(args, "seconds", "part", "plot");
            float seconds = o.PositiveFloat("seconds") ?? 0.5f;
            string part = o.String("part") ?? "all";
            if (part != "all" && part != "sticks" && part != "scaling" && part != "crossover" && part != "world" && part != "locality")
                throw new UsageException($"--part must be all, sticks, scaling, crossover, world or locality, got '{part}'");
            if (o.String("plot") != null && part != "scaling") throw new UsageException("--plot goes with --part scaling");
            if (part == "scaling") { Scaling(seconds, o.String("plot")); return 0; }
            if (part == "crossover") { Crossover(seconds); return 0; }
            if (part == "world") { WorldBench.Run(seconds); return 0; }
            if (part == "locality") { LocalityBench.Run(seconds); return 0; }
            Console.WriteLine($"{"problem",-14} {"sticks",8} {"sequential",12} {"colored x1",12} {"colored all",12} {"scalar x1",12} {"C loop, JIT",12}  ns per stick projection (median of 5)");
            foreach (var (name, make) in new (string, Func<VerletParticleSystem>)[]
                     { ("chain 1000", () => BenchProblems.Chain()), ("cloth 64x64", () => BenchProblems.Cloth(64)), ("cloth 512x512", () => BenchProblems.Cloth(512)) })
            {
                using var system = make();
                double seq = Measure(system, SolverMode.Sequential, JobsUtility.JobWorkerCount, seconds);
                double one = Measure(system, SolverMode.Colored, 0, seconds);
                double all = Measure(system, SolverMode.Colored, JobsUtility.JobWorkerMaximumCount, seconds);
                double scalar = Measure(system, SolverMode.Colored, 0, seconds, Kernel.ScalarReference);
                system.OrderSticks(SolverMode.Sequential);
                var reference = new ReferenceLoop(system, BenchProblems.H);
                double loop = MedianNsPerStick(reference.Sweep, reference.ConstraintCount, seconds);
                Console.WriteLine($"{name,-14} {system.StickCount,8} {seq,12:F2} {one,12:F2} {all,12:F2} {scalar,12:F2} {loop,12:F2}");
            }
            if (part == "sticks") return 0;
            Console.WriteLine();
            Console.WriteLine("collisions: 8^3 jelly cube resting on a plane, 60 Hz frames of 10 substeps");
            double baseline = MeasureFrame(null, seconds, out _);
            double single = 0;
            foreach (int distant in new[] { 0, 1000 })
            {
                double ms = MeasureFrame(BenchProblems.GroundAndDistantSpheres(distant), seconds, out int candidates);
                if (distant == 0) single = ms;
                double ns = (ms - baseline) * 1e6 / (candidates * 10.0);
                Console.WriteLine($"  {distant + 1,5} colliders: {ms,8:F3} ms/frame, contacts {ns,6:F1} ns per candidate per substep" + (distant > 0 ? $", {ms / single:F2}x the one-collider frame" : ""));
            }
            Console.WriteLine($"  no collisions: {baseline,8:F3} ms/frame");
            Console.WriteLine();
            SkinBench.Run(seconds);
            Console.WriteLine();
            WorldBench.Run(seconds);
            return 0;
        }

        /// <summary>Cloth sides whose structural stick counts 2 g (g - 1) run from about 1k to 1M.</summary>
        public static readonly int[] ScalingSides = { 23, 32, 45, 64, 90, 128, 181, 256, 362, 512, 708 };

        /// <summary>ns per stick against size for the three paths; prints a table and optionally plots it.</summary>
        static void Scaling(float seconds, string plot)
        {
            Console.WriteLine($"{"cloth",-10} {"sticks",8} {"sequential",12} {"colored x1",12} {"colored all",12}  ns per stick projection (median of 5)");
            var rows = new List<(int sticks, double seq, double one, double all)>();
            foreach (int g in ScalingSides)
            {
                using var system = BenchProblems.Cloth(g);
                double seq = Measure(system, SolverMode.Sequential, JobsUtility.JobWorkerCount, seconds);
                double one = Measure(system, SolverMode.Colored, 0, seconds);
                double all = Measure(system, SolverMode.Colored, JobsUtility.JobWorkerMaximumCount, seconds);
                rows.Add((system.StickCount, seq, one, all));
                Console.WriteLine($"{g + "x" + g,-10} {system.StickCount,8} {seq,12:F2} {one,12:F2} {all,12:F2}");
            }
            foreach (var (label, pick) in new (string, Func<(int, double seq, double one, double all), double>)[] { ("sequential", r => r.seq), ("colored x1", r => r.one), ("colored all", r => r.all) })
            {
                double lo = double.MaxValue, hi = 0;
                foreach (var r in rows) { lo = Math.Min(lo, pick(r)); hi = Math.Max(hi, pick(r)); }
                Console.WriteLine($"  {label}: max / min over 1k..1M sticks = {hi / lo:F2}");
            }
            if (plot != null)
            {
                var points = new List<Report.KernelPoint>();
                foreach (var r in rows)
                    foreach (var (kernel, ns) in new[] { ("sequential", r.seq), ("colored x1", r.one), ("colored all", r.all) })
                        points.Add(new Report.KernelPoint { Kernel = kernel, Sticks = r.sticks, NsPerProjection = ns, MsPerSweep = ns * r.sticks / 1e6 });
                Report.BenchPlots.CostAgainstSize(points, plot);
                Console.WriteLine($"wrote {plot}");
            }
        }

        /// <summary>One job per sweep against a job per colour batch on all threads, by cloth size.</summary>
        static void Crossover(float seconds)
        {
            Console.WriteLine($"{"cloth",-10} {"sticks",8} {"one job",12} {"job/batch",12}  ns per stick projection on {JobsUtility.JobWorkerMaximumCount + 1} threads (median of 5)");
            foreach (int g in new[] { 16, 23, 32, 45, 64, 76, 90, 108, 128, 181, 256 })
            {
                using var system = BenchProblems.Cloth(g);
                double one = Measure(system, SolverMode.Colored, JobsUtility.JobWorkerMaximumCount, seconds, Kernel.Lanes, StickScheduling.OneJob);
                double per = Measure(system, SolverMode.Colored, JobsUtility.JobWorkerMaximumCount, seconds, Kernel.Lanes, StickScheduling.JobPerBatch);
                Console.WriteLine($"{g + "x" + g,-10} {system.StickCount,8} {one,12:F2} {per,12:F2}  {(per < one ? "job per batch" : "one job")}");
            }
            Console.WriteLine($"StickSolver.OneJobBelowSticks = {StickSolver.OneJobBelowSticks}");
        }

        /// <summary>Which kernel a colored sweep uses: the solver's lane kernel, or the scalar kernel on the same batches (reference).</summary>
        public enum Kernel { Lanes, ScalarReference }

        /// <summary>Median ms per frame of the bench jelly cube with <paramref name="colliders"/> (none: no collision solver).</summary>
        static double MeasureFrame(Collision.ColliderShape[] colliders, float seconds, out int candidates)
        {
            using var sim = new SoftbodySimulation(BenchProblems.Jelly(8), SolverSettings.Default);
            using var collisions = colliders == null ? null : new Collision.CollisionSolver(colliders, Collision.CollisionSettings.Default);
            if (collisions != null) sim.AddConstraintSolver(collisions);
            for (int f = 0; f < 60; f++) sim.Step();
            var samples = new double[5];
            var clock = new Stopwatch();
            for (int s = 0; s < samples.Length; s++)
            {
                clock.Restart();
                int frames = 0;
                while (clock.Elapsed.TotalSeconds < seconds / samples.Length) { sim.Step(); frames++; }
                samples[s] = clock.Elapsed.TotalMilliseconds / frames;
            }
            Array.Sort(samples);
            candidates = collisions?.CandidateCount ?? 0;
            return samples[2];
        }

        /// <summary>Median over 5 runs of about <paramref name="seconds"/> / 5 each of one stick sweep per repetition.</summary>
        public static double Measure(VerletParticleSystem system, SolverMode mode, int workers, float seconds,
            Kernel kernel = Kernel.Lanes, StickScheduling scheduling = StickScheduling.Auto)
        {
            int saved = JobsUtility.JobWorkerCount;
            JobsUtility.JobWorkerCount = workers;
            try
            {
                system.OrderSticks(mode);
                var solver = new StickSolver { Scheduling = scheduling };
                var context = new SubstepContext { H = BenchProblems.H, InvH = 1f / BenchProblems.H, HPrevious = BenchProblems.H, Iterations = 1, Mode = mode };
                void Sweep()
                {
                    if (mode == SolverMode.Colored && kernel == Kernel.ScalarReference) ScalarBatches(system, context);
                    else solver.Schedule(system, context, default).Complete();
                }
                return MedianNsPerStick(Sweep, system.StickCount, seconds);
            }
            finally { JobsUtility.JobWorkerCount = saved; }
        }

        /// <summary>Median over 5 runs of about <paramref name="seconds"/> / 5 each of <paramref name="sweep"/>, in ns per stick.</summary>
        static double MedianNsPerStick(Action sweep, int sticks, float seconds)
        {
            sweep();
            var clock = Stopwatch.StartNew();
            int reps = 0;
            while (clock.Elapsed.TotalSeconds < seconds / 10) { sweep(); reps++; }
            reps = Math.Max(1, reps * 2);
            var samples = new double[5];
            for (int s = 0; s < samples.Length; s++)
            {
                clock.Restart();
                for (int r = 0; r < reps; r++) sweep();
                samples[s] = clock.Elapsed.TotalMilliseconds * 1e6 / ((double)reps * sticks);
            }
            Array.Sort(samples);
            return samples[2];
        }

        /// <summary>The scalar reference: every colour batch with the scalar kernel in one job on the calling thread.</summary>
        public static void ScalarBatches(VerletParticleSystem system, in SubstepContext context) =>
            IJobExtensions.Run(ProjectSticksJob.Over(system, context, 0, system.StickCount));
    }
}
