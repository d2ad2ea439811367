using System.Runtime.CompilerServices;
using Unity.Mathematics;

namespace OpenPbd.Constraints
{
    /// <summary>
    /// The fixed constraint of the thesis: C(x) = x - anchor = 0, projected exactly (x = anchor) because a pinned particle
    /// has inverse mass 0. It is applied after every other constraint in each iteration, so nothing moves a pin afterwards.
    /// </summary>
    public static class PinConstraint
    {
        /// <summary>Holds <paramref name="position"/> at <paramref name="anchor"/>.</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static void Project(ref float3 position, float3 anchor) => position = anchor;
    }
}
