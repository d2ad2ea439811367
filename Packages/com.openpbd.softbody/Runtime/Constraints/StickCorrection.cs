using System.Runtime.CompilerServices;
using Unity.Mathematics;

namespace OpenPbd.Constraints
{
    /// <summary>
    /// The result of one stick projection: the multiplier step delta-lambda along the unit direction n from b to a.
    /// Particle a moves by wa delta-lambda n and b by -wb delta-lambda n (returned by value, so the solver's loop keeps
    /// everything in registers).
    /// </summary>
    public struct StickCorrection
    {
        public float DeltaLambda;
        public float3 Direction;

        /// <summary>A skipped (degenerate or inactive) constraint: no motion.</summary>
        public static StickCorrection None => default;

        /// <summary>Moves the two displacements: dxa += wa dl n, dxb -= wb dl n.</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public void Apply(ref float3 dxa, ref float3 dxb, float wa, float wb)
        {
            float3 step = DeltaLambda * Direction;
            dxa += wa * step;
            dxb -= wb * step;
        }
    }
}
