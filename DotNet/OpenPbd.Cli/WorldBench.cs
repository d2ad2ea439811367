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
    /// of them asleep against all awake.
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
                Console.WriteLine($"world: {Bodies} Softbody components of {Particles} particles, {JobsUtility.JobWorkerCount + 1} threads, ms per fixed step (median of 5)");
                double together = Measure(seconds);
                SoftbodyWorld.Enabled = false;
                double alone = Measure(seconds);
                SoftbodyWorld.Enabled = true;
                Console.WriteLine($"  100 awake, stepped together:       {together,8:F3}");
                Console.WriteLine($"  100 awake, each completes its own: {alone,8:F3}   together is {alone / together:F2}x faster (goal: at least 1.5x)");
                for (int k = 0; k < 90; k++) bodies[k].Sleep();
                double asleep = Measure(seconds);
                Console.WriteLine($"  90 asleep, 10 awake:               {asleep,8:F3}   {100 * asleep / together:F1} % of all awake (goal: at most 15 %)");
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

        /// <summary>Median of 5 samples of ms per player-loop frame (one fixed step each), after 20 warm-up frames.</summary>
        static double Measure(float seconds)
        {
            for (int i = 0; i < 20; i++) PlayerLoop.RunFrame();
            return BenchTiming.MedianMs(PlayerLoop.RunFrame, seconds);
        }
    }
}
