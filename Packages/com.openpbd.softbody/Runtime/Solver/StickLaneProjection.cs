using System.Runtime.CompilerServices;
using OpenPbd.Constraints;
using OpenPbd.Dynamics;
using Unity.Collections;
using Unity.Mathematics;

namespace OpenPbd.Solver
{
    /// <summary>
    /// Projects a colour batch four sticks at a time: each group of four consecutive slots is gathered into
    /// <see cref="StickLanes"/> (the sticks' particle indices, material and multipliers read from the solver-order arrays,
    /// the particles' positions, displacements and inverse masses through those indices), solved by
    /// <see cref="DistanceConstraint.SolveXpbd(in StickLanes, float)"/> and scattered back. A batch's last group may hold
    /// fewer than four sticks: its unused lanes repeat the group's first stick with every kind mask off, and are neither
    /// solved nor written (masked lanes, not a scalar tail loop). A group holding a PBD or damper stick is projected
    /// stick by stick with <see cref="StickProjection.Project"/>; colouring puts a batch's XPBD sticks first, so at most one
    /// group per batch mixes models. The sticks of a group share no particle (they are in one colour batch), so the order
    /// of the writes does not matter and the result is bit-identical to the scalar kernel's.
    /// </summary>
    public static class StickLaneProjection
    {
        /// <summary>Sticks per group.</summary>
        public const int Lanes = 4;

        /// <summary>Projects the batch [start, end) group by group: full groups of four, then the masked tail.</summary>
        [MethodImpl(MethodImplOptions.NoInlining)] // one compiled batch loop with the group kernel inlined, whatever calls it
        public static void ProjectBatch(int start, int end, in NativeArray<float3> positions, NativeArray<float3> displacements,
            in NativeArray<float> inverseMasses, in NativeArray<Stick> sticks, NativeArray<float> lambdas, in SubstepContext context)
        {
            int first = start;
            for (; first + Lanes <= end; first += Lanes)
                ProjectGroup(first, Lanes, positions, displacements, inverseMasses, sticks, lambdas, context);
            if (first < end) ProjectTail(first, end - first, positions, displacements, inverseMasses, sticks, lambdas, context);
        }

        /// <summary>A batch's last group of 1 to 3 sticks (its own compiled copy of the kernel, so full groups have no lane-count tests).</summary>
        [MethodImpl(MethodImplOptions.NoInlining)]
        public static void ProjectTail(int first, int count, in NativeArray<float3> positions, NativeArray<float3> displacements,
            in NativeArray<float> inverseMasses, in NativeArray<Stick> sticks, NativeArray<float> lambdas, in SubstepContext context) =>
            ProjectGroup(first, count, positions, displacements, inverseMasses, sticks, lambdas, context);

        /// <summary>Slots [start, end) stick by stick with the scalar kernel, in slot order (a mixed-model group, the sequential overflow batch, a sequential sweep's damper or PBD stick).</summary>
        [MethodImpl(MethodImplOptions.NoInlining)] // kept out of the lane loop, so that its code stays small
        public static void ProjectScalar(int start, int end, in NativeArray<float3> positions, NativeArray<float3> displacements,
            in NativeArray<float> inverseMasses, in NativeArray<Stick> sticks, NativeArray<float> lambdas, in SubstepContext context)
        {
            for (int slot = start; slot < end; slot++) StickProjection.Project(slot, positions, displacements, inverseMasses, sticks, lambdas, context);
        }

        /// <summary>Projects the <paramref name="count"/> (1 to 4) sticks in slots [first, first + count), which share no particle.</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static void ProjectGroup(int first, int count, in NativeArray<float3> positions, NativeArray<float3> displacements,
            in NativeArray<float> inverseMasses, in NativeArray<Stick> sticks, NativeArray<float> lambdas, in SubstepContext context)
        {
            Stick s0 = sticks[first];
            Stick s1 = count > 1 ? sticks[first + 1] : s0;
            Stick s2 = count > 2 ? sticks[first + 2] : s0;
            Stick s3 = count > 3 ? sticks[first + 3] : s0;
            if (s0.Model != StickModel.Xpbd || s1.Model != StickModel.Xpbd || s2.Model != StickModel.Xpbd || s3.Model != StickModel.Xpbd)
            {
                ProjectScalar(first, first + count, positions, displacements, inverseMasses, sticks, lambdas, context);
                return;
            }
            int a0 = s0.A, a1 = s1.A, a2 = s2.A, a3 = s3.A, b0 = s0.B, b1 = s1.B, b2 = s2.B, b3 = s3.B;
            // Each lane vector is built straight from the four loads (no float3 temporaries), as a gather would.
            var lanes = new StickLanes
            {
                DxaX = new float4(displacements[a0].x, displacements[a1].x, displacements[a2].x, displacements[a3].x),
                DxaY = new float4(displacements[a0].y, displacements[a1].y, displacements[a2].y, displacements[a3].y),
                DxaZ = new float4(displacements[a0].z, displacements[a1].z, displacements[a2].z, displacements[a3].z),
                DxbX = new float4(displacements[b0].x, displacements[b1].x, displacements[b2].x, displacements[b3].x),
                DxbY = new float4(displacements[b0].y, displacements[b1].y, displacements[b2].y, displacements[b3].y),
                DxbZ = new float4(displacements[b0].z, displacements[b1].z, displacements[b2].z, displacements[b3].z),
                // offset = xa0 - xb0 per component, as StickProjection computes it
                OffsetX = new float4(positions[a0].x, positions[a1].x, positions[a2].x, positions[a3].x) - new float4(positions[b0].x, positions[b1].x, positions[b2].x, positions[b3].x),
                OffsetY = new float4(positions[a0].y, positions[a1].y, positions[a2].y, positions[a3].y) - new float4(positions[b0].y, positions[b1].y, positions[b2].y, positions[b3].y),
                OffsetZ = new float4(positions[a0].z, positions[a1].z, positions[a2].z, positions[a3].z) - new float4(positions[b0].z, positions[b1].z, positions[b2].z, positions[b3].z),
                Wa = new float4(inverseMasses[a0], inverseMasses[a1], inverseMasses[a2], inverseMasses[a3]),
                Wb = new float4(inverseMasses[b0], inverseMasses[b1], inverseMasses[b2], inverseMasses[b3]),
                RestLength = new float4(s0.RestLength, s1.RestLength, s2.RestLength, s3.RestLength),
                Compliance = new float4(s0.Compliance, s1.Compliance, s2.Compliance, s3.Compliance),
                Damping = new float4(s0.Damping, s1.Damping, s2.Damping, s3.Damping),
                Lambda = new float4(lambdas[first], count > 1 ? lambdas[first + 1] : 0f, count > 2 ? lambdas[first + 2] : 0f, count > 3 ? lambdas[first + 3] : 0f),
            };
            if (count == Lanes && s0.Kind == StickKind.Bilateral && s1.Kind == StickKind.Bilateral && s2.Kind == StickKind.Bilateral && s3.Kind == StickKind.Bilateral)
                lanes.Bilateral = true;
            else
            {
                lanes.Bilateral = new bool4(s0.Kind == StickKind.Bilateral, count > 1 && s1.Kind == StickKind.Bilateral, count > 2 && s2.Kind == StickKind.Bilateral, count > 3 && s3.Kind == StickKind.Bilateral);
                lanes.TensionOnly = new bool4(s0.Kind == StickKind.TensionOnly, count > 1 && s1.Kind == StickKind.TensionOnly, count > 2 && s2.Kind == StickKind.TensionOnly, count > 3 && s3.Kind == StickKind.TensionOnly);
                lanes.CompressionOnly = new bool4(s0.Kind == StickKind.CompressionOnly, count > 1 && s1.Kind == StickKind.CompressionOnly, count > 2 && s2.Kind == StickKind.CompressionOnly, count > 3 && s3.Kind == StickKind.CompressionOnly);
            }
            StickLaneCorrection k = DistanceConstraint.SolveXpbd(lanes, context.InvH);
            // step = delta-lambda n; dxa += wa step, dxb -= wb step; lambda += delta-lambda (StickProjection's order).
            float4 stepX = k.DeltaLambda * k.DirectionX, stepY = k.DeltaLambda * k.DirectionY, stepZ = k.DeltaLambda * k.DirectionZ;
            float4 axX = lanes.DxaX + lanes.Wa * stepX, axY = lanes.DxaY + lanes.Wa * stepY, axZ = lanes.DxaZ + lanes.Wa * stepZ;
            float4 bxX = lanes.DxbX - lanes.Wb * stepX, bxY = lanes.DxbY - lanes.Wb * stepY, bxZ = lanes.DxbZ - lanes.Wb * stepZ;
            float4 lambda = lanes.Lambda + k.DeltaLambda;
            displacements[a0] = new float3(axX.x, axY.x, axZ.x);
            displacements[b0] = new float3(bxX.x, bxY.x, bxZ.x);
            lambdas[first] = lambda.x;
            if (count == 1) return;
            displacements[a1] = new float3(axX.y, axY.y, axZ.y);
            displacements[b1] = new float3(bxX.y, bxY.y, bxZ.y);
            lambdas[first + 1] = lambda.y;
            if (count == 2) return;
            displacements[a2] = new float3(axX.z, axY.z, axZ.z);
            displacements[b2] = new float3(bxX.z, bxY.z, bxZ.z);
            lambdas[first + 2] = lambda.z;
            if (count == 3) return;
            displacements[a3] = new float3(axX.w, axY.w, axZ.w);
            displacements[b3] = new float3(bxX.w, bxY.w, bxZ.w);
            lambdas[first + 3] = lambda.w;
        }
    }
}
