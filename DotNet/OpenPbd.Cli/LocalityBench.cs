using System;
using System.Collections.Generic;
using OpenPbd.Dynamics;
using OpenPbd.Solver;
using Unity.Mathematics;

namespace OpenPbd.Cli
{
    /// <summary>
    /// openpbd bench --part locality: does the order of particles and sticks in memory matter? The C reference's cloths in
    /// three orders: natural (row-major particles, sticks along them, as a generator writes them), shuffled (particle ids
    /// and stick order permuted at random, as a file written by hand or by an editor may give them), and sorted again
    /// for locality (particles along a Morton curve of their positions, sticks by their lower then higher particle: what
    /// a loader could do). ns per stick projection, sequential and coloured on one thread, in interleaved rounds.
    /// </summary>
    static class LocalityBench
    {
        const int Rounds = 3;

        public static void Run(float seconds)
        {
            Console.WriteLine($"locality: cloths in three memory orders, ns per stick projection (best of {Rounds} interleaved rounds of medians of 5)");
            Console.WriteLine($"{"cloth",-9} {"order",-9} {"sequential",11} {"colored x1",11}");
            foreach (int g in new[] { 128, 512 })
            {
                var orders = new (string name, VerletParticleSystem system)[] { ("natural", Build(g, 0)), ("shuffled", Build(g, 1)), ("sorted", Build(g, 2)) };
                var seq = new double[orders.Length];
                var col = new double[orders.Length];
                for (int k = 0; k < orders.Length; k++) seq[k] = col[k] = double.PositiveInfinity;
                try
                {
                    for (int r = 0; r < Rounds; r++)
                        for (int k = 0; k < orders.Length; k++)
                        {
                            seq[k] = Math.Min(seq[k], BenchCommand.Measure(orders[k].system, SolverMode.Sequential, 0, seconds));
                            col[k] = Math.Min(col[k], BenchCommand.Measure(orders[k].system, SolverMode.Colored, 0, seconds));
                        }
                    for (int k = 0; k < orders.Length; k++)
                        Console.WriteLine($"{g + "x" + g,-9} {orders[k].name,-9} {seq[k],11:F2} {col[k],11:F2}" +
                                          (k > 0 ? $"   {seq[k] / seq[0]:F2}x and {col[k] / col[0]:F2}x natural" : ""));
                }
                finally
                {
                    foreach (var o in orders) o.system.Dispose();
                }
            }
        }

        /// <summary>The g x g cloth in order 0 (natural), 1 (shuffled) or 2 (shuffled, then sorted for locality).</summary>
        internal static VerletParticleSystem Build(int g, int order)
        {
            BenchProblems.ClothParts(g, StickModel.Xpbd, out var particles, out var sticks, out var pins);
            if (order == 0) return new VerletParticleSystem(particles, sticks, pins);
            var random = new Random(13);
            int[] place = Permutation(particles.Count, random); // particle i goes to slot place[i]
            Shuffle(sticks, random);
            if (order == 2)
            {
                var shuffled = new float3[particles.Count];
                for (int i = 0; i < particles.Count; i++) shuffled[place[i]] = particles[i].Position;
                int[] morton = MortonPlaces(shuffled);
                for (int i = 0; i < place.Length; i++) place[i] = morton[place[i]];
            }
            var moved = new Particle[particles.Count];
            for (int i = 0; i < particles.Count; i++) moved[place[i]] = particles[i];
            var remapped = new List<Stick>(sticks.Count);
            foreach (var s in sticks)
            {
                Stick t = s;
                t.A = place[s.A];
                t.B = place[s.B];
                remapped.Add(t);
            }
            if (order == 2) remapped.Sort((p, q) => Low(p) != Low(q) ? Low(p).CompareTo(Low(q)) : High(p).CompareTo(High(q)));
            var movedPins = new List<Pin>();
            foreach (var pin in pins) movedPins.Add(new Pin { Particle = place[pin.Particle], Anchor = pin.Anchor });
            return new VerletParticleSystem(moved, remapped, movedPins);
        }

        static int Low(Stick s) => math.min(s.A, s.B);
        static int High(Stick s) => math.max(s.A, s.B);

        static int[] Permutation(int n, Random random)
        {
            var p = new int[n];
            for (int i = 0; i < n; i++) p[i] = i;
            Shuffle(p, random);
            return p;
        }

        /// <summary>Fisher-Yates.</summary>
        static void Shuffle<T>(IList<T> list, Random random)
        {
            for (int i = list.Count - 1; i > 0; i--)
            {
                int j = random.Next(i + 1);
                (list[i], list[j]) = (list[j], list[i]);
            }
        }

        /// <summary>For each point, its slot when the points are sorted along a 3D Morton (Z-order) curve of their positions.</summary>
        static int[] MortonPlaces(float3[] points)
        {
            float3 lo = float.PositiveInfinity, hi = float.NegativeInfinity;
            foreach (var p in points) { lo = math.min(lo, p); hi = math.max(hi, p); }
            float3 scale = 1023f / math.max(hi - lo, 1e-9f);
            var codes = new ulong[points.Length];
            var order = new int[points.Length];
            for (int i = 0; i < points.Length; i++)
            {
                float3 q = (points[i] - lo) * scale;
                codes[i] = Spread((uint)q.x) | Spread((uint)q.y) << 1 | Spread((uint)q.z) << 2;
                order[i] = i;
            }
            Array.Sort(codes, order);
            var place = new int[points.Length];
            for (int slot = 0; slot < order.Length; slot++) place[order[slot]] = slot;
            return place;
        }

        /// <summary>The 10 low bits of <paramref name="v"/> spread to every third bit.</summary>
        static ulong Spread(uint v)
        {
            ulong x = v & 0x3ff;
            x = (x | x << 16) & 0x30000ff;
            x = (x | x << 8) & 0x300f00f;
            x = (x | x << 4) & 0x30c30c3;
            x = (x | x << 2) & 0x9249249;
            return x;
        }
    }
}
