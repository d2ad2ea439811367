using System.Runtime.CompilerServices;
using Unity.Mathematics;

namespace OpenPbd.Constraints
{
    /// <summary>
    /// The fixed constraint of the thesis: C(x) = x - anchor = 0, projected exactly because a pinned particle has inverse
    /// mass 0: its substep displacement becomes anchor - x0 (x0 its position at the start of the substep), so a moving
    /// anchor gives the particle the anchor's velocity. Applied after every other constraint in each iteration.
    /// </summary>
    public static class PinConstraint
    {
        /// <summary>Holds the particle that started the substep at <paramref name="start"/> at <paramref name="anchor"/>.</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static void Project(ref float3 displacement, float3 start, float3 anchor) => displacement = anchor - start;
    }
}
