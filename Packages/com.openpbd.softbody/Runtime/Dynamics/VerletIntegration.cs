using System.Runtime.CompilerServices;
using Unity.Mathematics;

namespace OpenPbd.Dynamics
{
    /// <summary>
    /// Time-corrected position Verlet (Dickinson 2005's Verlet for a variable step) in velocity form. With v the mean
    /// velocity over the last substep h_prev (v = (x - x_prev) / h_prev), a substep h predicts the displacement
    /// <code>
    /// dx = v h (1 - drag) + a h (h + h_prev) / 2
    /// </code>
    /// which for h = h_prev is the thesis' x' = x + (x - x_prev)(1 - drag) + a h^2, and for constant acceleration is exact
    /// whatever the sequence of steps. With h_prev = 0 (the first substep, v the instantaneous velocity) it is the Taylor
    /// step v h + a h^2 / 2. Constraints then correct dx, and <see cref="Commit"/> sets v = dx / h, x += dx.
    /// Keeping dx (small) apart from x (large) keeps float32 precision when substeps are short: rounding of x never
    /// feeds back into the velocity. The predicted displacement is clamped to maxSpeed h.
    /// </summary>
    public static class VerletIntegration
    {
        /// <summary>The predicted displacement of one free particle over one substep.</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float3 Predict(float3 velocity, float3 acceleration, float h, float hPrevious, float drag, float maxSpeed)
        {
            float3 displacement = velocity * (h * (1f - drag)) + acceleration * (h * 0.5f * (h + hPrevious));
            float maxDisplacement = maxSpeed * h;
            float lengthSq = math.lengthsq(displacement);
            if (lengthSq > maxDisplacement * maxDisplacement)
                displacement *= maxDisplacement / math.sqrt(lengthSq);
            return displacement;
        }

        /// <summary>
        /// Whether a body whose fastest particle moves at <paramref name="fastest"/> (m/s) after a step has reached the clamp
        /// of <see cref="Predict"/> (within float rounding of maxSpeed h / h): where a diverging body ends up.
        /// </summary>
        public static bool AtSpeedLimit(float fastest, float maxSpeed) => fastest >= 0.999f * maxSpeed;

        /// <summary>Ends a substep: v = dx / h, x += dx.</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static void Commit(ref float3 position, ref float3 velocity, float3 displacement, float h)
        {
            velocity = displacement / h; // a true division: a shared rounded 1/h would bias every velocity the same way
            position += displacement;
        }
    }
}
