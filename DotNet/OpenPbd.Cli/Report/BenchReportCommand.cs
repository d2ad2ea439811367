using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.IO;
using System.Linq;
using OpenPbd.Dynamics;
using OpenPbd.Solver;

namespace OpenPbd.Cli.Report
{
    /// <summary>
    /// openpbd bench report [--quick] [--out DIR] [--docs]: speed against error. Runs every scene of
    /// <see cref="BenchScene"/> over the sweep (substeps x iterations, PBD and XPBD), marks the Pareto fronts, checks Small
    /// Steps' prediction, recommends settings per scene kind, measures the projection kernels, and writes report.md,
    /// runs.csv, kernels.csv and PNG plots into DIR (default bench-report). --docs also regenerates the speed-against-error
    /// part of the manual's performance page, the recommendation in the Softbody page and their pictures.
    /// </summary>
    public static class BenchReportCommand
    {
        public static readonly int[] Substeps = { 1, 2, 5, 10, 20, 50, 100 };
        public static readonly int[] Iterations = { 1, 2, 5, 10, 20 };
        public static readonly int[] QuickSubsteps = { 1, 2, 10, 20 };
        public static readonly int[] QuickIterations = { 1, 2, 10 };
        public static readonly string[] Models = { "XPBD", "PBD" };

        public static int Run(IEnumerable<string> args)
        {
            var o = new Options(args, new[] { "quick", "docs" }, "out");
            bool quick = o.Flag("quick");
            bool docs = o.Flag("docs");
            if (o.Positional.Count > 0) throw new UsageException($"bench report takes no file, got '{o.Positional[0]}'");
            string dir = o.String("out") ?? "bench-report";
            if (File.Exists(dir)) throw new UsageException($"--out {dir} is a file: give a folder");
            Directory.CreateDirectory(dir);
            var result = Measure(quick, Console.Error);
            BenchReportWriter.Write(result, dir);
            Console.WriteLine($"wrote {Path.Combine(dir, BenchReportWriter.ReportFile)} ({result.Runs.Count} runs over {result.Scenes.Count(s => s.SkipReason == null)} scenes" +
                              $"{(result.Scenes.Any(s => s.SkipReason != null) ? ", " + result.Scenes.Count(s => s.SkipReason != null) + " skipped" : "")}), {BenchReportWriter.RunsFile}, {BenchReportWriter.KernelsFile} and the plots");
            foreach (var line in BenchReportWriter.Headline(result)) Console.WriteLine(line);
            if (docs)
            {
                string root = ProjectRoot() ?? throw new UsageException("--docs: no Unity project (ProjectSettings and Packages) above the working directory");
                foreach (var written in BenchReportWriter.UpdateDocs(result, dir, root)) Console.WriteLine("updated " + written);
            }
            return 0;
        }

        /// <summary>Everything the report shows.</summary>
        public sealed class Result
        {
            public bool Quick;
            public List<BenchScene> Scenes = new List<BenchScene>();
            public List<BenchRun> Runs = new List<BenchRun>();
            public List<SmallStepsCheck> Checks = new List<SmallStepsCheck>();
            public List<Recommendation> Recommendations = new List<Recommendation>();
            public List<KernelPoint> Kernels = new List<KernelPoint>(), Sizes = new List<KernelPoint>(), Threads = new List<KernelPoint>();
            public int[] Substeps, Iterations;
            public double Seconds;
            public DateTime Date;
        }

        public static List<BenchScene> Scenes(bool quick)
        {
            return new List<BenchScene>
            {
                new ChainScene(1f), new ChainScene(1000f), new ChainScene(100000f),
                new OscillatorScene(), new PendulumScene(),
                new ClothScene(quick ? 16 : 64), new JellyScene(quick ? 4 : 10),
                new JBeamScene(JBeamScene.FindCorpus(), quick ? 30 : 60),
            };
        }

        public static Result Measure(bool quick, TextWriter log)
        {
            var clock = Stopwatch.StartNew();
            var result = new Result { Quick = quick, Date = DateTime.UtcNow, Substeps = quick ? QuickSubsteps : Substeps, Iterations = quick ? QuickIterations : Iterations };
            result.Scenes = Scenes(quick);
            int repeats = quick ? 1 : 3;
            foreach (var scene in result.Scenes)
            {
                if (scene.SkipReason != null)
                {
                    log?.WriteLine($"{scene.Name}: skipped, {scene.SkipReason}");
                    continue;
                }
                var sceneClock = Stopwatch.StartNew();
                scene.PrepareReference(quick, log);
                foreach (var model in Models)
                    foreach (int s in result.Substeps)
                        foreach (int i in result.Iterations)
                            result.Runs.Add(scene.Run(model, s, i, repeats, out _));
                log?.WriteLine($"{scene.Name}: {result.Substeps.Length * result.Iterations.Length * Models.Length} runs in {sceneClock.Elapsed.TotalSeconds:F1} s");
            }
            BenchAnalysis.MarkFronts(result.Runs);
            foreach (var group in result.Runs.GroupBy(r => (r.Scene, r.Model)))
                result.Checks.Add(BenchAnalysis.CheckSmallSteps(group.ToList()));
            result.Recommendations = BenchAnalysis.Recommend(result.Runs, BenchAnalysis.Targets);

            double seconds = quick ? 0.1 : 0.6;
            int g = quick ? 72 : 128, maxThreads = KernelBench.MaxThreads;
            log?.WriteLine("kernels ...");
            result.Kernels.Add(KernelBench.Measure("sequential, XPBD", g, StickModel.Xpbd, SolverMode.Sequential, 1, seconds));
            result.Kernels.Add(KernelBench.Measure("sequential, PBD", g, StickModel.Pbd, SolverMode.Sequential, 1, seconds));
            result.Kernels.Add(KernelBench.Measure("coloured, XPBD, 1 thread", g, StickModel.Xpbd, SolverMode.Colored, 1, seconds));
            result.Kernels.Add(KernelBench.Measure("coloured, PBD, 1 thread", g, StickModel.Pbd, SolverMode.Colored, 1, seconds));
            if (maxThreads > 1)
                result.Kernels.Add(KernelBench.Measure($"coloured, XPBD, {maxThreads} threads", g, StickModel.Xpbd, SolverMode.Colored, maxThreads, seconds));
            foreach (int sticks in quick ? new[] { 1000, 10_000, 100_000 } : new[] { 1000, 10_000, 100_000, 1_000_000 })
            {
                int side = KernelBench.SideFor(sticks);
                double s = sticks >= 1_000_000 ? 2 * seconds : seconds;
                result.Sizes.Add(KernelBench.Measure("sequential", side, StickModel.Xpbd, SolverMode.Sequential, 1, s));
                result.Sizes.Add(KernelBench.Measure($"coloured, {maxThreads} threads", side, StickModel.Xpbd, SolverMode.Colored, maxThreads, s));
            }
            int threadSide = quick ? 128 : 362;
            for (int t = 1; t <= maxThreads; t++)
                result.Threads.Add(KernelBench.Measure("coloured, XPBD", threadSide, StickModel.Xpbd, SolverMode.Colored, t, seconds));
            result.Seconds = clock.Elapsed.TotalSeconds;
            return result;
        }

        static string ProjectRoot()
        {
            foreach (var start in new[] { Directory.GetCurrentDirectory(), AppContext.BaseDirectory })
                for (var d = new DirectoryInfo(start); d != null; d = d.Parent)
                    if (Directory.Exists(Path.Combine(d.FullName, "ProjectSettings")) && Directory.Exists(Path.Combine(d.FullName, "Packages")))
                        return d.FullName;
            return null;
        }
    }
}
