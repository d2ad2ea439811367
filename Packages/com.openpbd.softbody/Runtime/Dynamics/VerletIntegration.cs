using System.Runtime.CompilerServices;
using Unity.Mathematics;

namespace OpenPbd.Dynamics
{
    /// <summary>
    /// Time-corrected position Verlet (Dickinson 2005's form of Verlet for a variable step): with substep h after a substep
    /// h_prev,
    /// <code>
    /// x' = x + (x - x_prev)(h / h_prev)(1 - drag) + a h (h + h_prev) / 2,   x_prev' = x
    /// </code>
    /// which for h = h_prev is the thesis' x' = x + (x - x_prev)(1 - drag) + a h^2 and for constant acceleration is exact
    /// whatever the sequence of steps. The displacement is clamped to maxSpeed h.
    /// </summary>
    public static class VerletIntegration
    {
        /// <summary>Advances one particle by one substep.</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static void Predict(ref float3 position, ref float3 previousPosition, float3 acceleration,
            float h, float hPrevious, float drag, float maxSpeed)
        {
            float3 displacement = (position - previousPosition) * ((h / hPrevious) * (1f - drag))
                                  + acceleration * (h * 0.5f * (h + hPrevious));
            float maxDisplacement = maxSpeed * h;
            float lengthSq = math.lengthsq(displacement);
            if (lengthSq > maxDisplacement * maxDisplacement)
                displacement *= maxDisplacement / math.sqrt(lengthSq);
            previousPosition = position;
            position += displacement;
        }

        /// <summary>The velocity Verlet carries implicitly: (x - x_prev) / h_prev.</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float3 Velocity(float3 position, float3 previousPosition, float hPrevious) =>
            (position - previousPosition) / hPrevious;
    }
}
