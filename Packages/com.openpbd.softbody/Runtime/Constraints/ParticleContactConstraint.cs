using System.Runtime.CompilerServices;
using Unity.Mathematics;

namespace OpenPbd.Constraints
{
    /// <summary>
    /// Two particles of radii r_a and r_b may not overlap: C(x) = |x_a - x_b| - (r_a + r_b) &gt;= 0, a unilateral PBD
    /// constraint (Müller et al. 2007, "Position Based Dynamics", section 3.3; particle contacts as in Macklin et al. 2014,
    /// "Unified Particle Physics for Real-Time Applications", section 5). When violated, with n = (x_a - x_b) / |x_a - x_b|
    /// and inverse masses w_a, w_b:
    /// <code>dx_a = -w_a / (w_a + w_b) C n,   dx_b = +w_b / (w_a + w_b) C n</code>
    /// which conserves momentum (m_a dx_a + m_b dx_b = 0). The correction |C| is capped at a given length: for a pair
    /// that started the substep overlapping, the caller passes v_max h, so a deep overlap is resolved at v_max instead of
    /// in one substep (as <see cref="Collision.ContactConstraint"/> does for colliders). Coincident particles (no
    /// direction) and two pinned ones are left alone.
    /// </summary>
    public static class ParticleContactConstraint
    {
        /// <summary>
        /// Separates particles now at <paramref name="a"/> and <paramref name="b"/> (any common frame) to the distance
        /// <paramref name="rest"/> = r_a + r_b if closer, by at most <paramref name="maxCorrection"/> (m): adds the
        /// corrections to <paramref name="da"/> and <paramref name="db"/>. Returns whether they were in contact.
        /// </summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static bool Project(float3 a, float3 b, float wa, float wb, float rest, float maxCorrection, ref float3 da, ref float3 db)
        {
            if (wa + wb <= 0f) return false;
            float3 d = a - b;
            float lengthSq = math.lengthsq(d);
            if (lengthSq >= rest * rest || lengthSq < 1e-24f) return false;
            float length = math.sqrt(lengthSq);
            float3 correction = math.min(rest - length, maxCorrection) / (length * (wa + wb)) * d;
            da += wa * correction;
            db -= wb * correction;
            return true;
        }
    }
}
