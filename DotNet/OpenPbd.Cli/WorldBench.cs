using System;
using System.Collections.Generic;
using System.IO;
using OpenPbd.Assets;
using OpenPbd.Components;
using OpenPbd.IO;
using Unity.Jobs.LowLevel.Unsafe;
using UnityEngine;
using UnityEngine.Harness;
using Object = UnityEngine.Object;

namespace OpenPbd.Cli
{
    /// <summary>
    /// openpbd bench --part world: Softbody components in the harness's player loop (play mode, 50 Hz fixed steps), 100
    /// small cloths (64 particles, 112 sticks, one corner pinned, 10 substeps) 1 m apart, on every thread: ms per fixed
    /// step with <see cref="SoftbodyWorld"/> stepping them together against each body completing its own jobs, and with 90
    /// of them asleep against all awake; the three cases in interleaved rounds, so that each round's ratios compare runs
    /// made moments apart (this machine's speed drifts by up to 4x within minutes).
    /// </summary>
    static class WorldBench
    {
        const int Bodies = 100, Particles = 64;

        public static void Run(float seconds)
        {
            int workers = JobsUtility.JobWorkerCount;
            float capture = Time.captureDeltaTime, fixedDt = Time.fixedDeltaTime;
            JobsUtility.JobWorkerCount = JobsUtility.JobWorkerMaximumCount;
            PlayerLoop.EnterPlayMode();
            Time.captureDeltaTime = Time.fixedDeltaTime = 0.02f;
            var objects = new List<Object>();
            try
            {
                var bodies = Scene(objects);
                float each = Math.Max(MinSampleSeconds, seconds / (3 * Rounds));
                Console.WriteLine($"world: {Bodies} Softbody components of {Particles} particles, {JobsUtility.JobWorkerCount + 1} threads, ms per fixed step;");
                Console.WriteLine($"  {Rounds} interleaved rounds of the three cases, each timed over {each:F2} s after {Warmup} warm-up frames");
                var together = new double[Rounds];
                var alone = new double[Rounds];
                var asleep = new double[Rounds];
                int short100 = 0;
                for (int r = 0; r < Rounds; r++)
                {
                    foreach (var b in bodies) b.WakeUp();
                    together[r] = Sample(each);
                    if (SoftbodyWorld.LastSteppedBodies != Bodies) short100++;
                    SoftbodyWorld.Enabled = false;
                    alone[r] = Sample(each);
                    SoftbodyWorld.Enabled = true;
                    for (int k = 0; k < 90; k++) bodies[k].Sleep();
                    asleep[r] = Sample(each);
                }
                var faster = new double[Rounds];
                var share = new double[Rounds];
                for (int r = 0; r < Rounds; r++)
                {
                    faster[r] = alone[r] / together[r];
                    share[r] = 100 * asleep[r] / together[r];
                }
                Array.Sort(faster);
                Array.Sort(share);
                Console.WriteLine($"  100 awake, stepped together:       {BenchTiming.Median(together),8:F3}   (median of the rounds)");
                Console.WriteLine($"  100 awake, each completes its own: {BenchTiming.Median(alone),8:F3}   together is {BenchTiming.Median(faster):F2}x faster (rounds {faster[0]:F2}-{faster[Rounds - 1]:F2}; goal: at least 1.5x)");
                Console.WriteLine($"  90 asleep, 10 awake:               {BenchTiming.Median(asleep),8:F3}   {BenchTiming.Median(share):F1} % of all awake (rounds {share[0]:F1}-{share[Rounds - 1]:F1}; goal: at most 15 %)");
                if (short100 > 0) Console.WriteLine($"  warning: in {short100} rounds some bodies fell asleep while all were to be awake");
            }
            finally
            {
                foreach (var o in objects) Object.DestroyImmediate(o);
                SoftbodyWorld.Enabled = true;
                PlayerLoop.ExitPlayMode();
                Time.captureDeltaTime = capture;
                Time.fixedDeltaTime = fixedDt;
                JobsUtility.JobWorkerCount = workers;
            }
        }

        static List<Softbody> Scene(List<Object> objects)
        {
            var text = new StringWriter();
            JsonBody.Write(text, Particles);
            var asset = SoftbodyConfigAsset.Create(text.ToString(), "cloth.json", BodyFormat.Json, out _);
            objects.Add(asset);
            var settings = SoftbodySettings.Default;
            settings.substeps = 10;
            settings.sleepTime = 1e6f; // asleep only when put to sleep: a settled cloth would otherwise fall asleep mid-sample
            var bodies = new List<Softbody>();
            for (int k = 0; k < Bodies; k++)
            {
                var go = new GameObject("cloth " + k);
                objects.Add(go);
                go.SetActive(false);
                go.transform.position = new Vector3(k % 10, 0f, k / 10);
                var body = go.AddComponent<Softbody>();
                body.source = new SoftbodySource { kind = SoftbodySourceKind.ConfigAsset, configAsset = asset };
                body.settings = settings;
                go.SetActive(true);
                bodies.Add(body);
            }
            return bodies;
        }

        const int Rounds = 5, Warmup = 10;
        const float MinSampleSeconds = 0.25f;

        /// <summary>ms per player-loop frame (one fixed step each) over about <paramref name="seconds"/>, after the warm-up frames.</summary>
        static double Sample(float seconds)
        {
            for (int i = 0; i < Warmup; i++) PlayerLoop.RunFrame();
            var clock = System.Diagnostics.Stopwatch.StartNew();
            int frames = 0;
            do { PlayerLoop.RunFrame(); frames++; } while (clock.Elapsed.TotalSeconds < seconds);
            return clock.Elapsed.TotalMilliseconds / frames;
        }
    }
}
