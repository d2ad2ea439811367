using OpenPbd.Constraints;
using Unity.Burst;
using Unity.Collections;
using Unity.Jobs;
using Unity.Mathematics;

namespace OpenPbd.Collision
{
    /// <summary>
    /// Separates the candidate particle pairs of two bodies simulated in different systems, once per Gauss-Seidel
    /// iteration (forwards to <see cref="ParticleContactConstraint.Project"/>); <see cref="Solver.SimulationWorld"/> gathers the
    /// pairs once per frame. B's positions are moved into A's frame by <see cref="OffsetB"/> (origin B - origin A).
    /// </summary>
    [BurstCompile(FloatMode = FloatMode.Deterministic)]
    public struct BodyContactsJob : IJob
    {
        [ReadOnly] public NativeArray<float3> PositionsA, PositionsB;
        public NativeArray<float3> DisplacementsA, DisplacementsB;
        [ReadOnly] public NativeArray<float> InverseMassesA, InverseMassesB, RadiiA, RadiiB;
        [ReadOnly] public NativeArray<int2> Pairs;
        public int PairCount;
        public float DefaultRadiusA, DefaultRadiusB;
        public float3 OffsetB;

        /// <summary>The substep's v_max h (m): the most a pair that started the substep overlapping is separated by per projection.</summary>
        public float MaxDepenetration;

        public void Execute()
        {
            for (int k = 0; k < PairCount; k++)
            {
                int i = Pairs[k].x, j = Pairs[k].y;
                float3 da = DisplacementsA[i], db = DisplacementsB[j];
                float rest = (RadiiA[i] > 0f ? RadiiA[i] : DefaultRadiusA) + (RadiiB[j] > 0f ? RadiiB[j] : DefaultRadiusB);
                float3 a0 = PositionsA[i], b0 = PositionsB[j] + OffsetB;
                float cap = math.distancesq(a0, b0) < rest * rest ? MaxDepenetration : float.PositiveInfinity;
                if (!ParticleContactConstraint.Project(a0 + da, b0 + db, InverseMassesA[i], InverseMassesB[j], rest, cap, ref da, ref db)) continue;
                DisplacementsA[i] = da;
                DisplacementsB[j] = db;
            }
        }
    }
}
