using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.Linq;

namespace OpenPbd.Cli
{
    /// <summary>The benches' timing: a median of samples, each a run repeated for a share of the time given.</summary>
    static class BenchTiming
    {
        /// <summary>The median of <paramref name="values"/> (the mean of the middle two for an even count), NaN for none; the values are left as they are.</summary>
        public static double Median(IEnumerable<double> values)
        {
            double[] sorted = values.ToArray();
            Array.Sort(sorted);
            int n = sorted.Length;
            return n == 0 ? double.NaN : n % 2 == 1 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
        }

        /// <summary>
        /// Median of 5 timings of <paramref name="run"/> repeated for about seconds / 5 each (after one untimed run), in ms
        /// per run. With the environment variable OPENPBD_BENCH_SAMPLES=1 every sample is printed too.
        /// </summary>
        public static double MedianMs(Action run, float seconds)
        {
            run();
            var samples = new double[5];
            var clock = new Stopwatch();
            for (int s = 0; s < samples.Length; s++)
            {
                clock.Restart();
                int reps = 0;
                do { run(); reps++; } while (clock.Elapsed.TotalSeconds < seconds / samples.Length);
                samples[s] = clock.Elapsed.TotalMilliseconds / reps;
            }
            Array.Sort(samples);
            if (Environment.GetEnvironmentVariable("OPENPBD_BENCH_SAMPLES") == "1")
                Console.WriteLine("    samples (ms): " + string.Join(" ", Array.ConvertAll(samples, x => x.ToString("F3", System.Globalization.CultureInfo.InvariantCulture))));
            return samples[2];
        }
    }
}
