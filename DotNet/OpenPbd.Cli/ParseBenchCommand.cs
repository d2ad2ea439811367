using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.IO;
using System.Linq;
using OpenPbd.IO;
using OpenPbd.JBeam;

namespace OpenPbd.Cli
{
    /// <summary>openpbd parse-bench: JBeam parse and load throughput (MB/s) over a folder or file, median of 5 runs.</summary>
    static class ParseBenchCommand
    {
        public static int Run(IEnumerable<string> args)
        {
            var o = new Options(args, "seconds");
            if (o.Positional.Count != 1) throw new UsageException("parse-bench takes one file or folder");
            string path = o.Positional[0];
            var files = Directory.Exists(path) ? Directory.GetFiles(path, "*.jbeam", SearchOption.AllDirectories) : new[] { path };
            var texts = files.Select(f => new KeyValuePair<string, string>(f, File.ReadAllText(f))).ToArray();
            double bytes = files.Sum(f => new FileInfo(f).Length);
            float seconds = o.PositiveFloat("seconds") ?? 2f;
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
    }
}
