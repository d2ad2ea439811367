using System.Runtime.CompilerServices;
using OpenPbd.Constraints;
using OpenPbd.Dynamics;
using Unity.Collections;
using Unity.Mathematics;

namespace OpenPbd.Solver
{
    /// <summary>Applies the distance-constraint kernel of one stick slot to the particle arrays (shared by the stick jobs).</summary>
    public static class StickProjection
    {
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static void Project(int slot, NativeArray<float3> positions, NativeArray<float3> previousPositions,
            NativeArray<float> inverseMasses, NativeArray<Stick> sticks, NativeArray<float> lambdas, in SubstepContext context)
        {
            Stick s = sticks[slot];
            float3 xa = positions[s.A], xb = positions[s.B];
            float wa = inverseMasses[s.A], wb = inverseMasses[s.B];
            if (s.Model == StickModel.Xpbd)
            {
                float lambda = lambdas[slot];
                DistanceConstraint.ProjectXpbd(ref xa, ref xb, previousPositions[s.A], previousPositions[s.B], wa, wb,
                    s.RestLength, s.Compliance, s.Damping, s.Kind, context.H, ref lambda);
                lambdas[slot] = lambda;
            }
            else
            {
                float k = context.CorrectPbdStiffness ? DistanceConstraint.EffectiveStiffness(s.Stiffness, context.Iterations) : s.Stiffness;
                DistanceConstraint.ProjectPbd(ref xa, ref xb, wa, wb, s.RestLength, k, s.Kind);
            }
            positions[s.A] = xa;
            positions[s.B] = xb;
        }
    }
}
