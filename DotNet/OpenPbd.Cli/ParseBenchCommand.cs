using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.Globalization;
using System.IO;
using System.Linq;
using OpenPbd.IO;
using OpenPbd.JBeam;

namespace OpenPbd.Cli
{
    /// <summary>
    /// openpbd parse-bench: JBeam parse and load throughput (MB/s) over a folder or file, median of 5 runs; or, for a .json
    /// file or <c>--generate N</c> (a generated body of N particles and about 2N sticks), the JSON reader's throughput from
    /// the file and its peak memory against the native state of the simulation it builds.
    /// </summary>
    static class ParseBenchCommand
    {
        public static int Run(IEnumerable<string> args)
        {
            var o = new Options(args, "seconds", "generate");
            float seconds = o.PositiveFloat("seconds") ?? 2f;
            int? generate = o.Int("generate", 1, 50_000_000);
            if (generate.HasValue)
            {
                if (o.Positional.Count != 0) throw new UsageException("parse-bench --generate N takes no file");
                string file = Path.Combine(Path.GetTempPath(), $"openpbd-generated-{generate.Value}-{Guid.NewGuid():N}.json");
                try
                {
                    using (var w = new StreamWriter(file)) JsonBody.Write(w, generate.Value);
                    return RunJson(file, seconds);
                }
                finally { File.Delete(file); }
            }
            if (o.Positional.Count != 1) throw new UsageException("parse-bench takes one file or folder");
            string path = o.Positional[0];
            if (!Directory.Exists(path) && path.EndsWith(".json", StringComparison.OrdinalIgnoreCase)) return RunJson(path, seconds);
            var files = Directory.Exists(path) ? Directory.GetFiles(path, "*.jbeam", SearchOption.AllDirectories) : new[] { path };
            var texts = files.Select(f => new KeyValuePair<string, string>(f, File.ReadAllText(f))).ToArray();
            double bytes = files.Sum(f => new FileInfo(f).Length);
            Console.WriteLine($"{files.Length} files, {bytes / 1e6:F3} MB");
            foreach (var (name, work) in new (string, Action)[]
                     {
                         ("parse", () => { foreach (var t in texts) JBeamParser.Parse(t.Value, t.Key, new List<ConfigMessage>(), new List<ConfigMessage>()); }),
                         ("parse+load+map", () => { foreach (var t in texts) JBeamMapping.ToParticleConfig(JBeamLoader.Load(new[] { t })); }),
                     })
            {
                work();
                var samples = new double[5];
                for (int s = 0; s < samples.Length; s++)
                {
                    var clock = Stopwatch.StartNew();
                    int reps = 0;
                    while (clock.Elapsed.TotalSeconds < seconds / samples.Length) { work(); reps++; }
                    samples[s] = bytes * reps / clock.Elapsed.TotalSeconds / 1e6;
                }
                Array.Sort(samples);
                Console.WriteLine($"{name,-16} {samples[2],8:F1} MB/s (median of 5)");
            }
            return 0;
        }

        /// <summary>
        /// The first read measures memory: the growth of the process's peak resident set over the read (Linux: VmHWM, reset
        /// first; elsewhere the peak working set), against the native bytes of the simulation built from the result
        /// (<see cref="Dynamics.VerletParticleSystem.NativeBytes"/>). Then rounds until <paramref name="seconds"/> pass, at
        /// least 3: each a read and a pass of Newtonsoft's tokenizer alone, from a collected heap; the median and best MB/s
        /// of each, and the median of the rounds' tokenizer / read time ratios.
        /// </summary>
        static int RunJson(string path, float seconds)
        {
            double bytes = new FileInfo(path).Length;
            Console.WriteLine($"{path}: {bytes / 1e6:F1} MB");
            GC.Collect();
            GC.WaitForPendingFinalizers();
            long before = ResidentBytes(out bool linux);
            long allocated = GC.GetTotalAllocatedBytes(true);
            var clock = Stopwatch.StartNew();
            var read = ParticleConfigReader.ReadFile(path);
            double first = clock.Elapsed.TotalSeconds;
            long peak = PeakResidentBytes(linux) - before;
            allocated = GC.GetTotalAllocatedBytes(true) - allocated;
            if (!read.Succeeded)
            {
                foreach (var e in read.Errors.Take(10)) Console.Error.WriteLine(e);
                return 1;
            }
            long native;
            using (var simulation = read.Config.CreateSimulation()) native = simulation.System.NativeBytes;
            Console.WriteLine($"{read.Config.Particles.Count} particles, {read.Config.Sticks.Count} sticks; native state {native / 1e6:F1} MB " +
                              "(VerletParticleSystem.NativeBytes)");
            Console.WriteLine($"first read {first:F2} s ({bytes / first / 1e6:F1} MB/s), peak memory +{peak / 1e6:F0} MB " +
                              $"({(linux ? "VmHWM" : "peak working set")}) = {(double)peak / native:F2}x the native state, {allocated / 1e6:F0} MB allocated");
            read = null;
            // Rounds of one read and one tokenizer pass, back to back, so that both see the same machine: on a shared
            // machine whose speed changes from one second to the next, the ratio within a round is the steady figure.
            var reads = new List<double>();
            var tokens = new List<double>();
            var ratios = new List<double>();
            double readCpu = 0, readWall = 0;
            var total = Stopwatch.StartNew();
            using var process = Process.GetCurrentProcess();
            while (reads.Count < 3 || total.Elapsed.TotalSeconds < seconds)
            {
                GC.Collect(); // each read starts from a collected heap, as a load does
                process.Refresh();
                var cpuBefore = process.TotalProcessorTime;
                clock.Restart();
                ParticleConfigReader.ReadFile(path);
                double readSeconds = clock.Elapsed.TotalSeconds;
                process.Refresh();
                readCpu += (process.TotalProcessorTime - cpuBefore).TotalSeconds;
                readWall += readSeconds;
                GC.Collect();
                clock.Restart();
                Tokens(path);
                double tokenSeconds = clock.Elapsed.TotalSeconds;
                reads.Add(bytes / readSeconds / 1e6);
                tokens.Add(bytes / tokenSeconds / 1e6);
                ratios.Add(tokenSeconds / readSeconds);
            }
            Console.WriteLine($"read             {BenchTiming.Median(reads),8:F1} MB/s median, {reads.Max(),6:F1} best of {reads.Count} " +
                              $"({bytes * reads.Count / readCpu / 1e6:F1} MB per CPU second, {readCpu / readWall:P0} of the wall time on CPU)");
            Console.WriteLine($"JsonTextReader   {BenchTiming.Median(tokens),8:F1} MB/s median, {tokens.Max(),6:F1} best");
            Console.WriteLine($"read / tokenizer {BenchTiming.Median(ratios),8:F2} median of the rounds' ratios (min {ratios.Min():F2}, max {ratios.Max():F2})");
            Console.WriteLine("(JsonTextReader: Newtonsoft's tokenizer alone over the same file, right after each read: the floor of any reader built on it)");
            return 0;
        }

        static void Tokens(string path)
        {
            using var text = new StreamReader(path, System.Text.Encoding.UTF8, true, 1 << 16);
            using var reader = new Newtonsoft.Json.JsonTextReader(text) { DateParseHandling = Newtonsoft.Json.DateParseHandling.None };
            while (reader.Read()) { }
        }

        static long ResidentBytes(out bool linux)
        {
            linux = File.Exists("/proc/self/clear_refs");
            if (linux)
            {
                try { File.WriteAllText("/proc/self/clear_refs", "5"); } // resets VmHWM to the current resident set
                catch (Exception e) when (e is IOException || e is UnauthorizedAccessException) { linux = false; }
            }
            if (linux) return StatusKilobytes("VmRSS:") * 1024;
            using var p = Process.GetCurrentProcess();
            return p.WorkingSet64;
        }

        static long PeakResidentBytes(bool linux)
        {
            if (linux) return StatusKilobytes("VmHWM:") * 1024;
            using var p = Process.GetCurrentProcess();
            return p.PeakWorkingSet64;
        }

        static long StatusKilobytes(string field)
        {
            foreach (var line in File.ReadLines("/proc/self/status"))
                if (line.StartsWith(field, StringComparison.Ordinal))
                    return long.Parse(line.Substring(field.Length).Trim().Split(' ')[0], CultureInfo.InvariantCulture);
            return 0;
        }
    }

    /// <summary>
    /// A generated JSON body for benchmarks: N particles on a square grid 0.01 m apart, one stick to each right and lower
    /// neighbour (about 2N sticks), ids "p0", "p1", ..., written compactly as a hand-written file would be.
    /// </summary>
    public static class JsonBody
    {
        public static void Write(TextWriter w, int particles)
        {
            int width = Math.Max(1, (int)Math.Ceiling(Math.Sqrt(particles)));
            var ci = CultureInfo.InvariantCulture;
            w.Write("{\n  \"format\": \"openpbd-softbody\",\n  \"version\": 1,\n  \"particles\": [\n");
            for (int i = 0; i < particles; i++)
            {
                w.Write("    {\"id\": \"p");
                w.Write(i.ToString(ci));
                w.Write("\", \"position\": [");
                w.Write((0.01 * (i % width)).ToString("0.##", ci));
                w.Write(", 0, ");
                w.Write((0.01 * (i / width)).ToString("0.##", ci));
                w.Write(i == 0 ? "], \"fixed\": true}" : "]}");
                w.Write(i + 1 < particles ? ",\n" : "\n");
            }
            w.Write("  ],\n  \"sticks\": [\n");
            bool first = true;
            for (int i = 0; i < particles; i++)
            {
                if ((i + 1) % width != 0 && i + 1 < particles) Stick(w, i, i + 1, ref first);
                if (i + width < particles) Stick(w, i, i + width, ref first);
            }
            w.Write("\n  ]\n}\n");
        }

        static void Stick(TextWriter w, int a, int b, ref bool first)
        {
            w.Write(first ? "    {\"a\": \"p" : ",\n    {\"a\": \"p");
            w.Write(a.ToString(CultureInfo.InvariantCulture));
            w.Write("\", \"b\": \"p");
            w.Write(b.ToString(CultureInfo.InvariantCulture));
            w.Write("\"}");
            first = false;
        }
    }
}
