using System;
using System.Collections.Generic;
using OpenPbd.Constraints;
using OpenPbd.Dynamics;
using OpenPbd.Solver;
using Unity.Burst;
using Unity.Collections;
using Unity.Jobs;
using Unity.Mathematics;

namespace OpenPbd.Collision
{
    /// <summary>
    /// Optional particle-particle collision (off unless added to a simulation): self-collision of a body, and collision
    /// between bodies simulated in the same <see cref="VerletParticleSystem"/>. Each iteration hashes the particles into a
    /// uniform grid of cell size 2 r_max (Teschner et al. 2003, "Optimized Spatial Hashing for Collision Detection of
    /// Deformable Objects") and pushes apart every pair closer than r_a + r_b (<see cref="ParticleContactConstraint"/>). Pairs joined by a stick
    /// never collide. Bodies in different systems collide through <see cref="SimulationWorld"/>.
    /// </summary>
    public sealed class ParticleCollisionSolver : IConstraintSolver, IDisposable
    {
        readonly float m_DefaultRadius;
        NativeArray<long> m_Joined;
        NativeArray<int> m_CellStart, m_CellEntries;

        public ParticleCollisionSolver(VerletParticleSystem system, float defaultRadius)
        {
            Check.Positive(defaultRadius, nameof(defaultRadius));
            m_DefaultRadius = defaultRadius;
            var joined = new List<long>();
            for (int s = 0; s < system.StickCount; s++) joined.Add(Key(system.Sticks[s].A, system.Sticks[s].B));
            joined.Sort();
            m_Joined = new NativeArray<long>(joined.ToArray(), Allocator.Persistent);
            int tableSize = math.max(16, 2 * system.ParticleCount);
            m_CellStart = new NativeArray<int>(tableSize + 1, Allocator.Persistent);
            m_CellEntries = new NativeArray<int>(system.ParticleCount, Allocator.Persistent);
        }

        internal static long Key(int a, int b) => ((long)math.min(a, b) << 32) | (uint)math.max(a, b);

        public void BeginFrame(VerletParticleSystem system, float frameDt) { }
        public void EndFrame(VerletParticleSystem system, float frameDt) { }
        public JobHandle ScheduleVelocityPass(VerletParticleSystem system, in SubstepContext context, JobHandle dependsOn) => dependsOn;

        ParticlePairsJob Job(VerletParticleSystem system) => new ParticlePairsJob
        {
            Positions = system.Positions,
            Displacements = system.Displacements,
            InverseMasses = system.InverseMasses,
            Radii = system.Radii,
            Joined = m_Joined,
            CellStart = m_CellStart,
            CellEntries = m_CellEntries,
            DefaultRadius = m_DefaultRadius,
        };


        public JobHandle Schedule(VerletParticleSystem system, in SubstepContext context, JobHandle dependsOn) => Job(system).Schedule(dependsOn);

        public void Dispose()
        {
            if (m_Joined.IsCreated) m_Joined.Dispose();
            if (m_CellStart.IsCreated) m_CellStart.Dispose();
            if (m_CellEntries.IsCreated) m_CellEntries.Dispose();
        }
    }

    /// <summary>Builds the spatial hash of the particles' current positions and separates overlapping pairs (sequentially).</summary>
    [BurstCompile(FloatMode = FloatMode.Deterministic)]
    public struct ParticlePairsJob : IJob
    {
        [ReadOnly] public NativeArray<float3> Positions;
        public NativeArray<float3> Displacements;
        [ReadOnly] public NativeArray<float> InverseMasses;
        [ReadOnly] public NativeArray<float> Radii;
        [ReadOnly] public NativeArray<long> Joined;
        public NativeArray<int> CellStart;
        public NativeArray<int> CellEntries;
        public float DefaultRadius;

        float Radius(int i) => Radii[i] > 0f ? Radii[i] : DefaultRadius;

        static int Hash(int3 cell, int size) => (int)((uint)((cell.x * 92837111) ^ (cell.y * 689287499) ^ (cell.z * 283923481)) % (uint)size);

        bool IsJoined(int a, int b)
        {
            long key = ParticleCollisionSolver.Key(a, b);
            int lo = 0, hi = Joined.Length - 1;
            while (lo <= hi)
            {
                int mid = (lo + hi) >> 1;
                long k = Joined[mid];
                if (k == key) return true;
                if (k < key) lo = mid + 1; else hi = mid - 1;
            }
            return false;
        }

        public void Execute()
        {
            int n = Positions.Length, size = CellStart.Length - 1;
            float maxRadius = 0f;
            for (int i = 0; i < n; i++) maxRadius = math.max(maxRadius, Radius(i));
            if (maxRadius <= 0f || n < 2) return;
            float cell = 2f * maxRadius;
            for (int c = 0; c <= size; c++) CellStart[c] = 0;
            for (int i = 0; i < n; i++) CellStart[Hash((int3)math.floor((Positions[i] + Displacements[i]) / cell), size)]++;
            int running = 0;
            for (int c = 0; c < size; c++) { running += CellStart[c]; CellStart[c] = running; }
            CellStart[size] = running;
            for (int i = 0; i < n; i++)
            {
                int h = Hash((int3)math.floor((Positions[i] + Displacements[i]) / cell), size);
                CellStart[h]--;
                CellEntries[CellStart[h]] = i;
            }
            for (int i = 0; i < n; i++)
            {
                float3 pi = Positions[i] + Displacements[i];
                int3 home = (int3)math.floor(pi / cell);
                for (int dx = -1; dx <= 1; dx++)
                    for (int dy = -1; dy <= 1; dy++)
                        for (int dz = -1; dz <= 1; dz++)
                        {
                            int h = Hash(home + new int3(dx, dy, dz), size);
                            for (int e = CellStart[h]; e < CellStart[h + 1]; e++)
                            {
                                int j = CellEntries[e];
                                if (j <= i) continue;
                                Separate(i, j);
                            }
                        }
            }
        }

        void Separate(int i, int j)
        {
            float3 di = Displacements[i], dj = Displacements[j];
            float3 pi = Positions[i] + di, pj = Positions[j] + dj;
            float rest = Radius(i) + Radius(j);
            if (math.distancesq(pi, pj) >= rest * rest || IsJoined(i, j)) return; // the binary search only for pairs in contact
            if (!ParticleContactConstraint.Project(pi, pj, InverseMasses[i], InverseMasses[j], rest, float.PositiveInfinity, ref di, ref dj)) return;
            Displacements[i] = di;
            Displacements[j] = dj;
        }
    }
}
