using System.Runtime.CompilerServices;
using OpenPbd.Constraints;
using OpenPbd.Dynamics;
using Unity.Collections;
using Unity.Mathematics;

namespace OpenPbd.Solver
{
    /// <summary>
    /// Applies the distance-constraint kernel of one stick slot to the substep's displacements (shared by the stick jobs),
    /// and accumulates the stick's multiplier: XPBD's lambda, and for PBD the sum of its corrections -k C / (wa + wb), which
    /// is XPBD's lambda at zero compliance, so that every model reports its force lambda / h^2 and yield and break limits
    /// work on PBD sticks too.
    /// </summary>
    public static class StickProjection
    {
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static void Project(int slot, NativeArray<float3> positions, NativeArray<float3> displacements,
            NativeArray<float> inverseMasses, NativeArray<Stick> sticks, NativeArray<float> lambdas, in SubstepContext context)
        {
            // Each model's branch loads what it needs: values loaded before the branch would be live across three paths,
            // and the JIT keeps such values in memory (a store and reload on the Gauss-Seidel chain of every stick).
            Stick s = sticks[slot];
            if (s.Model == StickModel.Xpbd) ProjectXpbd(slot, positions, displacements, inverseMasses, sticks, lambdas, context);
            else if (s.Model == StickModel.Damper)
            {
                float3 dxa = displacements[s.A], dxb = displacements[s.B];
                float wa = inverseMasses[s.A], wb = inverseMasses[s.B];
                float lambda = lambdas[slot];
                StickCorrection c = DistanceConstraint.SolveDamper(dxa, dxb, positions[s.A] - positions[s.B], wa, wb, s.Damping, s.Kind, context.H, lambda);
                lambdas[slot] = lambda + c.DeltaLambda;
                Apply(s, c, dxa, dxb, wa, wb, displacements);
            }
            else
            {
                float3 dxa = displacements[s.A], dxb = displacements[s.B];
                float wa = inverseMasses[s.A], wb = inverseMasses[s.B];
                float k = context.CorrectPbdStiffness ? DistanceConstraint.EffectiveStiffness(s.Stiffness, context.Iterations) : s.Stiffness;
                StickCorrection c = DistanceConstraint.SolvePbd(dxa, dxb, positions[s.A] - positions[s.B], wa, wb, s.RestLength, k, s.Kind);
                lambdas[slot] += c.DeltaLambda; // the same multiplier XPBD keeps: the force is lambda / h^2 (limits need it)
                Apply(s, c, dxa, dxb, wa, wb, displacements);
            }
        }

        /// <summary><see cref="Project"/> for a stick known to be <see cref="StickModel.Xpbd"/>.</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static void ProjectXpbd(int slot, NativeArray<float3> positions, NativeArray<float3> displacements,
            NativeArray<float> inverseMasses, NativeArray<Stick> sticks, NativeArray<float> lambdas, in SubstepContext context)
        {
            Stick s = sticks[slot];
            float3 dxa = displacements[s.A], dxb = displacements[s.B];
            float wa = inverseMasses[s.A], wb = inverseMasses[s.B];
            float lambda = lambdas[slot];
            StickCorrection c = DistanceConstraint.SolveXpbd(dxa, dxb, positions[s.A] - positions[s.B], wa, wb, s.RestLength, s.Compliance, s.Damping, s.Kind, context.InvH, lambda);
            lambdas[slot] = lambda + c.DeltaLambda;
            Apply(s, c, dxa, dxb, wa, wb, displacements);
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        static void Apply(in Stick s, in StickCorrection c, float3 dxa, float3 dxb, float wa, float wb, NativeArray<float3> displacements)
        {
            float3 step = c.DeltaLambda * c.Direction;
            displacements[s.A] = dxa + wa * step;
            displacements[s.B] = dxb - wb * step;
        }
    }
}
