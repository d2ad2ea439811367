using System;
using System.Collections.Generic;
using System.Diagnostics;
using OpenPbd.Dynamics;
using OpenPbd.Solver;
using Unity.Jobs.LowLevel.Unsafe;

namespace OpenPbd.Cli
{
    /// <summary>
    /// openpbd bench: ns per stick projection on the C reference's problems, sequential (natural order) and in colour
    /// batches on one thread and on all threads; collision frames; skinning (<see cref="SkinBench"/>). Quick medians; DotNet/OpenPbd.Benchmarks measures the same with BenchmarkDotNet.
    /// </summary>
    static class BenchCommand
    {
        public static int Run(IEnumerable<string> args)
        {
            var o = new Options(args, "seconds");
            float seconds = o.PositiveFloat("seconds") ?? 0.5f;
            Console.WriteLine($"{"problem",-14} {"sticks",8} {"sequential",12} {"colored x1",12} {"colored all",12}  ns per stick projection (median of 5)");
            foreach (var (name, make) in new (string, Func<VerletParticleSystem>)[]
                     { ("chain 1000", () => BenchProblems.Chain()), ("cloth 64x64", () => BenchProblems.Cloth(64)), ("cloth 512x512", () => BenchProblems.Cloth(512)) })
            {
                using var system = make();
                double seq = Measure(system, SolverMode.Sequential, JobsUtility.JobWorkerCount, seconds);
                double one = Measure(system, SolverMode.Colored, 0, seconds);
                double all = Measure(system, SolverMode.Colored, JobsUtility.JobWorkerMaximumCount, seconds);
                Console.WriteLine($"{name,-14} {system.StickCount,8} {seq,12:F2} {one,12:F2} {all,12:F2}");
            }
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
            return 0;
        }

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
        public static double Measure(VerletParticleSystem system, SolverMode mode, int workers, float seconds)
        {
            int saved = JobsUtility.JobWorkerCount;
            JobsUtility.JobWorkerCount = workers;
            try
            {
                system.OrderSticks(mode);
                var solver = new StickSolver();
                var context = new SubstepContext { H = BenchProblems.H, InvH = 1f / BenchProblems.H, HPrevious = BenchProblems.H, Iterations = 1 };
                void Sweep()
                {
                    if (mode == SolverMode.Sequential) solver.Run(system, context);
                    else solver.Schedule(system, context, default).Complete();
                }
                Sweep();
                var clock = Stopwatch.StartNew();
                int reps = 0;
                while (clock.Elapsed.TotalSeconds < seconds / 10) { Sweep(); reps++; }
                reps = Math.Max(1, reps * 2);
                var samples = new double[5];
                for (int s = 0; s < samples.Length; s++)
                {
                    clock.Restart();
                    for (int r = 0; r < reps; r++) Sweep();
                    samples[s] = clock.Elapsed.TotalMilliseconds * 1e6 / ((double)reps * system.StickCount);
                }
                Array.Sort(samples);
                return samples[2];
            }
            finally { JobsUtility.JobWorkerCount = saved; }
        }
    }
}
