using System;
using OpenPbd.Skinning;
using Unity.Collections;
using Unity.Mathematics;

namespace OpenPbd.Cli
{
    /// <summary>
    /// openpbd bench, skinning part: binding time (100k vertices to 2k particles), ns per handle update, CPU LBS vertices
    /// per second, and the rotation extraction's speed against its error (Newton-safeguarded vs the paper's iteration).
    /// </summary>
    static class SkinBench
    {
        public static void Run(float seconds)
        {
            var lattice = SkinBenchProblem.Lattice();
            var (vertices, normals) = SkinBenchProblem.Surface();
            var rest = lattice.Particles.ConvertAll(p => p.Position);
            using var handles = new SkinHandles(rest, lattice.Sticks);
            Console.WriteLine($"skinning: {vertices.Length} vertices on {handles.Count} particles ({lattice.Sticks.Count} sticks)");
            double bindMs = BenchTiming.MedianMs(() => SkinBinding.Bind(vertices, rest), seconds);
            Console.WriteLine($"  bind (KNN, K = 4):  {bindMs,9:F1} ms");
            using var mesh = new SkinnedMesh(vertices, normals, handles);
            using var positions = new NativeArray<float3>(handles.Count, Allocator.Persistent);
            int frame = 0;
            double updateMs = BenchTiming.MedianMs(() =>
            {
                SkinBenchProblem.Pose(handles.RestPositions, positions, frame++);
                handles.Update(positions);
            }, seconds);
            double poseMs = BenchTiming.MedianMs(() => SkinBenchProblem.Pose(handles.RestPositions, positions, frame++), seconds);
            Console.WriteLine($"  handle update:      {(updateMs - poseMs) * 1e6 / handles.Count,9:F1} ns per handle (rotation extraction, warm start, all threads)");
            double skinMs = BenchTiming.MedianMs(() => mesh.Skin(handles), seconds);
            Console.WriteLine($"  CPU LBS:            {vertices.Length / skinMs / 1e3,9:F1} M vertices/s (positions and normals, all threads)");
            Console.WriteLine();
            Console.WriteLine("rotation extraction, A = R S (stretch 0.5..2), warm start 5 degrees from R: error and cost per call");
            Console.WriteLine($"  {"method",-26} {"iterations",10} {"max error rad",14} {"ns per call",12}");
            foreach (bool newton in new[] { true, false })
                foreach (int cap in new[] { 1, 2, 3, RotationExtraction.DefaultMaxIterations })
                    Extraction(newton, cap, seconds / 4);
        }

        static void Extraction(bool newton, int cap, float seconds)
        {
            const int n = 4096;
            var random = new Random(5);
            var a = new float3x3[n];
            var start = new quaternion[n];
            var exact = new quaternion[n];
            for (int i = 0; i < n; i++)
            {
                quaternion r = Random(random);
                var q = new float3x3(Random(random));
                float3 s = new float3((float)random.NextDouble(), (float)random.NextDouble(), (float)random.NextDouble()) * 1.5f + 0.5f;
                a[i] = math.mul(new float3x3(r), math.mul(q, math.mul(new float3x3(s.x, 0, 0, 0, s.y, 0, 0, 0, s.z), math.transpose(q))));
                exact[i] = r;
                start[i] = math.mul(quaternion.AxisAngle(math.normalize(new float3(1f, 2f, 3f) + (float)random.NextDouble()), math.radians(5f)), r);
            }
            var work = new quaternion[n];
            long iterations = 0;
            float worst = 0f;
            Array.Copy(start, work, n);
            for (int i = 0; i < n; i++)
            {
                iterations += newton ? RotationExtraction.Extract(a[i], ref work[i], cap) : RotationExtraction.ExtractFixedPoint(a[i], ref work[i], cap);
                float4 d = math.mul(math.conjugate(work[i]), exact[i]).value;
                worst = math.max(worst, 2f * math.asin(math.min(1f, math.length(d.xyz))));
            }
            double ms = BenchTiming.MedianMs(() =>
            {
                Array.Copy(start, work, n);
                for (int i = 0; i < n; i++)
                    if (newton) RotationExtraction.Extract(a[i], ref work[i], cap);
                    else RotationExtraction.ExtractFixedPoint(a[i], ref work[i], cap);
            }, seconds);
            string name = (newton ? "Newton-safeguarded" : "Müller 2016 fixed point") + $", cap {cap}";
            Console.WriteLine($"  {name,-26} {(double)iterations / n,10:F2} {worst,14:E1} {ms * 1e6 / n,12:F1}");
        }

        static quaternion Random(Random random)
        {
            double u1 = random.NextDouble(), u2 = 2 * Math.PI * random.NextDouble(), u3 = 2 * Math.PI * random.NextDouble();
            double a = Math.Sqrt(1 - u1), b = Math.Sqrt(u1);
            return new quaternion((float)(a * Math.Sin(u2)), (float)(a * Math.Cos(u2)), (float)(b * Math.Sin(u3)), (float)(b * Math.Cos(u3)));
        }
    }
}
