using System;
using System.Collections.Generic;
using OpenPbd.Dynamics;
using Unity.Collections;
using Unity.Jobs;
using Unity.Mathematics;

namespace OpenPbd.Skinning
{
    /// <summary>
    /// One skin handle (bone) per particle, bound at the particles' rest positions X with identity rotation. Each update
    /// sets a handle's translation to its particle and its rotation to the one extracted from its stick neighbourhood
    /// (<see cref="HandleDeformation"/>, <see cref="RotationExtraction"/>), warm-started from the last update.
    /// Handles whose rest neighbours are collinear or absent take the fallback of <see cref="HandleFrame"/>.
    /// </summary>
    public sealed class SkinHandles : IDisposable
    {
        public const int InnerLoopBatchCount = 64;

        /// <summary>Bind-pose positions X_j.</summary>
        public NativeArray<float3> RestPositions;
        /// <summary>Neighbours of handle i are Neighbours[NeighbourStarts[i] .. NeighbourStarts[i + 1]).</summary>
        public NativeArray<int> NeighbourStarts;
        public NativeArray<HandleNeighbour> Neighbours;
        /// <summary>Current rotations R_j (warm start of the next update).</summary>
        public NativeArray<quaternion> Rotations;
        /// <summary>Current translations x_j.</summary>
        public NativeArray<float3> Translations;

        /// <summary>Handles at <paramref name="restPositions"/>, neighbours joined by the non-broken <paramref name="sticks"/>.</summary>
        public SkinHandles(IReadOnlyList<float3> restPositions, IReadOnlyList<Stick> sticks)
        {
            if (restPositions == null) throw new ArgumentNullException(nameof(restPositions));
            if (sticks == null) throw new ArgumentNullException(nameof(sticks));
            int n = restPositions.Count;
            var adjacency = new List<int>[n];
            for (int i = 0; i < n; i++)
            {
                Check.Finite(restPositions[i], $"restPositions[{i}]");
                adjacency[i] = new List<int>();
            }
            for (int s = 0; s < sticks.Count; s++)
            {
                Stick stick = sticks[s];
                Check.Index(stick.A, n, $"sticks[{s}].A");
                Check.Index(stick.B, n, $"sticks[{s}].B");
                if (stick.Kind == StickKind.Broken || stick.A == stick.B) continue;
                if (math.distancesq(restPositions[stick.A], restPositions[stick.B]) < 1e-20f) continue; // no direction
                if (!adjacency[stick.A].Contains(stick.B)) adjacency[stick.A].Add(stick.B);
                if (!adjacency[stick.B].Contains(stick.A)) adjacency[stick.B].Add(stick.A);
            }
            int total = 0;
            foreach (var list in adjacency) total += list.Count;
            RestPositions = new NativeArray<float3>(n, Allocator.Persistent);
            NeighbourStarts = new NativeArray<int>(n + 1, Allocator.Persistent);
            Neighbours = new NativeArray<HandleNeighbour>(total, Allocator.Persistent);
            Rotations = new NativeArray<quaternion>(n, Allocator.Persistent);
            Translations = new NativeArray<float3>(n, Allocator.Persistent);
            int k = 0;
            for (int i = 0; i < n; i++)
            {
                RestPositions[i] = restPositions[i];
                Translations[i] = restPositions[i];
                Rotations[i] = quaternion.identity;
                NeighbourStarts[i] = k;
                foreach (int j in adjacency[i])
                {
                    float3 offset = restPositions[j] - restPositions[i];
                    Neighbours[k++] = new HandleNeighbour { Particle = j, WeightedRestOffset = offset / math.lengthsq(offset) };
                }
            }
            NeighbourStarts[n] = k;
        }

        /// <summary>Handles for a particle system in its current state (taken as the rest state).</summary>
        public static SkinHandles FromSystem(VerletParticleSystem system)
        {
            if (system == null) throw new ArgumentNullException(nameof(system));
            return new SkinHandles(system.Positions.ToArray(), system.Sticks.ToArray());
        }

        public int Count => RestPositions.Length;

        /// <summary>Which part of handle <paramref name="i"/>'s rotation its neighbourhood determines.</summary>
        public HandleFrame Frame(int i)
        {
            Check.Index(i, Count, nameof(i));
            return HandleDeformation.Classify(Neighbours, NeighbourStarts[i], NeighbourStarts[i + 1]);
        }

        /// <summary>Schedules the update of every handle from <paramref name="positions"/> (one per handle).</summary>
        public JobHandle Schedule(NativeArray<float3> positions, JobHandle dependsOn = default)
        {
            if (positions.Length != Count) throw new ArgumentException($"positions has {positions.Length} entries, the handles {Count}", nameof(positions));
            var job = new HandleUpdateJob
            {
                Positions = positions,
                NeighbourStarts = NeighbourStarts,
                Neighbours = Neighbours,
                Rotations = Rotations,
                Translations = Translations,
            };
            return IJobParallelForExtensions.Schedule(job, Count, InnerLoopBatchCount, dependsOn);
        }

        /// <summary>Updates every handle from <paramref name="positions"/> now.</summary>
        public void Update(NativeArray<float3> positions) => Schedule(positions).Complete();

        public void Dispose()
        {
            if (RestPositions.IsCreated) RestPositions.Dispose();
            if (NeighbourStarts.IsCreated) NeighbourStarts.Dispose();
            if (Neighbours.IsCreated) Neighbours.Dispose();
            if (Rotations.IsCreated) Rotations.Dispose();
            if (Translations.IsCreated) Translations.Dispose();
        }
    }
}
