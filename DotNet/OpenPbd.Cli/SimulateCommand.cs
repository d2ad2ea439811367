using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.IO;
using System.Linq;
using OpenPbd.Diagnostics;
using OpenPbd.Dynamics;
using OpenPbd.IO;
using OpenPbd.Solver;

namespace OpenPbd.Cli
{
    /// <summary>openpbd simulate: runs a particle configuration headless and summarises speed and accuracy.</summary>
    static class SimulateCommand
    {
        public const string DefaultFile = "Assets/Resources/OpenPbd/clothesline.json";

        /// <summary>The most frames a run may ask for (the README); the solver's limits are <see cref="SimulationLimits"/>'.</summary>
        public const int MaxFrames = 10_000_000;

        public static int Run(IEnumerable<string> args)
        {
            var o = new Options(args, AssemblyArguments.With("frames", "dt", "substeps", "iterations", "mode", "report", "every", "png", "png-frames", "camera", "gif", "gif-every"));
            if (o.Positional.Count > 1) throw new UsageException("simulate takes one file");
            string file = o.Positional.Count == 1 ? o.Positional[0] : FindDefaultFile();
            int frames = o.Int("frames", 1, MaxFrames) ?? 600;
            int every = o.Int("every", 1) ?? 10;

            var body = AssemblyArguments.Read(file, o);
            foreach (var w in body.Warnings) Console.Error.WriteLine("warning: " + w);
            foreach (var e in body.Errors) Console.Error.WriteLine("error: " + e);
            if (!body.Succeeded) return 1;
            var config = body.Config;
            var settings = config.Solver;
            settings.Dt = o.PositiveFloat("dt", SimulationLimits.MinDt) ?? settings.Dt;
            settings.Substeps = o.Int("substeps", 1, SimulationLimits.MaxSubsteps) ?? settings.Substeps;
            settings.Iterations = o.Int("iterations", 1, SimulationLimits.MaxIterations) ?? settings.Iterations;
            var (field, limit) = SimulationLimits.SolverError(settings);
            if (field != null) throw new UsageException($"with these options the solver's {field} is out of range: {limit}");
            if (settings.Dt > settings.MaxFrameDt)
                Console.Error.WriteLine($"warning: frames of {settings.Dt:G4} s are clamped to the solver's longest frame (maxFrameDt) of {settings.MaxFrameDt:G4} s: " +
                                        $"{frames} frames simulate {frames * settings.MaxFrameDt:G4} s");
            var mode = o.String("mode");
            if (mode == "sequential") settings.Mode = SolverMode.Sequential;
            else if (mode == "colored") settings.Mode = SolverMode.Colored;
            else if (mode != null) throw new UsageException($"--mode must be sequential or colored, got '{mode}'");
            config.Solver = settings;

            SoftbodySimulation created;
            try { created = config.CreateSimulation(); }
            catch (ArgumentException e)
            {
                // A value the readers let through that the core refuses: said, never a stack trace.
                Console.Error.WriteLine($"error: {file}: the configuration cannot be simulated: {e.Message}");
                return 1;
            }
            using var sim = created;
            using var report = o.String("report") is string path ? new ReportWriter(CheckReportPath(path), file, settings, frames, every, o) : null;
            var start = Energy.Measure(sim.System, settings.Gravity, sim.PreviousSubstep);
            report?.Frame(sim, config.ParticleIds, start);
            var film = FilmstripWriter.FromOptions(o, frames, body);
            var gif = FilmstripWriter.GifFromOptions(o, frames, body);
            film?.Capture(0, sim.Time, sim.System);
            gif?.Capture(0, sim.Time, sim.System);
            var frameMs = new double[frames];
            long projections = 0;
            float maxStrain = start.MaxStrain;
            int clampedFrame = -1; // the first frame whose particles reached maxSpeed, where a diverging body ends
            var progress = new Progress();
            var clock = new Stopwatch();
            for (int f = 0; f < frames; f++)
            {
                clock.Restart();
                var step = sim.Step();
                clock.Stop();
                frameMs[f] = clock.Elapsed.TotalMilliseconds;
                projections += (long)step.Substeps * settings.Iterations * (sim.System.StickCount + sim.System.Pins.Length);
                // Every frame counts for the summary's max strain, whichever frames the report holds.
                var e = Energy.Measure(sim.System, settings.Gravity, sim.PreviousSubstep);
                maxStrain = Math.Max(maxStrain, e.MaxStrain);
                if (clampedFrame < 0 && VerletIntegration.AtSpeedLimit(sim.StepMaxSpeed, settings.MaxSpeed)) clampedFrame = f + 1;
                if (report != null && (f + 1) % every == 0) report.Frame(sim, config.ParticleIds, e);
                film?.Capture(f + 1, sim.Time, sim.System);
                gif?.Capture(f + 1, sim.Time, sim.System);
                progress.Report(() => $"frame {f + 1}/{frames} ({100.0 * (f + 1) / frames:F0}%)");
            }
            progress.Dispose();
            var end = Energy.Measure(sim.System, settings.Gravity, sim.PreviousSubstep);
            double totalMs = frameMs.Sum();
            double drift = end.Total - start.Total;
            Console.WriteLine($"file        {file}");
            Console.WriteLine($"particles   {sim.System.ParticleCount}   sticks {sim.System.StickCount}   pins {sim.System.Pins.Length}");
            Console.WriteLine($"frames      {frames} x {settings.Dt:G4} s, {settings.Substeps} substeps x {settings.Iterations} iterations, {settings.Mode}; simulated {sim.Time:G6} s");
            Console.WriteLine(projections > 0
                ? $"time        median {BenchTiming.Median(frameMs):F4} ms/frame, {1e6 * totalMs / projections:F1} ns per constraint projection"
                : $"time        median {BenchTiming.Median(frameMs):F4} ms/frame (no sticks or pins: no constraint projection to time)");
            Console.WriteLine($"max strain  {maxStrain:G4}");
            Console.WriteLine($"energy      start {start.Total:G6} J, end {end.Total:G6} J, drift {drift:G4} J" +
                              (Math.Abs(start.Total) > 0 ? $" ({drift / Math.Abs(start.Total):P3})" : " (no relative drift: the start energy is 0)"));
            if (clampedFrame > 0)
                Console.Error.WriteLine(FormattableString.Invariant($"warning: particles reached maxSpeed ({settings.MaxSpeed:G4} m/s) at frame {clampedFrame}, where every substep clamps them: if the body is not meant to move that fast, it is diverging (raise --iterations or --substeps, or use --mode colored); otherwise raise the solver's maxSpeed"));
            if (report != null) Console.WriteLine($"report      {o.String("report")}");
            if (film != null) Console.WriteLine($"png         {o.String("png")} ({film.PanelCount} frames, {film.Save().width} px wide)");
            if (gif != null) Console.WriteLine($"gif         {o.String("gif")} ({gif.SaveGif(settings.Dt * gif.Interval)} pictures, one every {gif.Interval} frames)");
            return 0;
        }

        /// <summary>The report's path, refused before any simulation when it is a folder or its folder does not exist.</summary>
        static string CheckReportPath(string path)
        {
            if (Directory.Exists(path)) throw new UsageException($"--report {path} is a folder: give a file path");
            string folder = Path.GetDirectoryName(Path.GetFullPath(path));
            if (!Directory.Exists(folder)) throw new UsageException($"--report {path}: the folder {folder} does not exist");
            return path;
        }

        /// <summary>The default sample, found from the working directory or the program's folder upwards.</summary>
        static string FindDefaultFile()
        {
            foreach (var start in new[] { Directory.GetCurrentDirectory(), AppContext.BaseDirectory })
                for (var d = new DirectoryInfo(start); d != null; d = d.Parent)
                {
                    var candidate = Path.Combine(d.FullName, DefaultFile);
                    if (File.Exists(candidate)) return candidate;
                }
            throw new UsageException($"no file given and {DefaultFile} not found above {Directory.GetCurrentDirectory()}");
        }
    }
}
