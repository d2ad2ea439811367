using System.Runtime.CompilerServices;
using Unity.Mathematics;

namespace OpenPbd.Skinning
{
    /// <summary>
    /// The rotational part R of a deformation matrix A: the proper rotation maximising tr(R^T A), found by the iteration
    /// of Müller, Bender, Chentanez, Macklin 2016 ("A Robust Method to Extract the Rotational Part of Deformations",
    /// MIG '16). With r_i and a_i the columns of R(q) and A, g = sum_i r_i x a_i the gradient of tr(R^T A) and
    /// t = tr(R^T A), their step is
    /// <code>
    /// omega = g / (|t| + eps),   q &lt;- exp(omega) q
    /// </code>
    /// which ascends but converges only linearly: by a factor 1/3 per iteration for A = I, and by
    /// 1 - (s_2 + s_3) / (s_1 + s_2 + s_3) when A stretches by s_1 along the rotation axis (hundreds of iterations for a
    /// 25:1 stretch). <see cref="Extract"/> keeps that step as its fallback and first tries the Newton step of the same
    /// objective (see <see cref="Step"/>), accepted only if it increases tr(R^T A): near the optimum the iteration then
    /// converges quadratically, so a warm start (last frame's q) needs 1 to 3 iterations. <see cref="ExtractFixedPoint"/>
    /// is the paper's iteration alone, for comparison.
    /// Both keep R a proper rotation (det +1, also for an inverted A with det A &lt; 0, where polar decomposition gives a
    /// reflection); A = 0 keeps q; a rank-1 A = u v^T turns v onto u and keeps the twist of q about u. A is scaled by its
    /// largest entry first (R is invariant to positive scaling), so no finite A overflows, and a non-finite step ends the
    /// iteration: q never becomes NaN. Rotations by exactly 180 degrees from the optimum are stationary points (g = 0);
    /// they have measure zero and any perturbation leaves them.
    /// </summary>
    public static class RotationExtraction
    {
        /// <summary>eps of the paper's denominator, relative to A scaled to a largest entry of 1.</summary>
        public const float Epsilon = 1e-9f;

        /// <summary>The largest turn of one step of <see cref="Extract"/> in radians.</summary>
        public const float MaxStep = 1f;

        /// <summary>The longest definite Newton step taken without checking that it increases tr(R^T A).</summary>
        public const float TrustedStep = 0.25f;

        /// <summary>|g| below this times (|t| + 1) ends <see cref="Extract"/>: 4 float32 epsilons.</summary>
        public const float GradientResolution = 4.8e-7f;

        /// <summary>Default iteration cap.</summary>
        public const int DefaultMaxIterations = 24;

        /// <summary>Default tolerance on the step angle |omega| in radians.</summary>
        public const float DefaultTolerance = 1e-6f;

        /// <summary>Refines <paramref name="q"/> towards the rotation of <paramref name="a"/> (safeguarded Newton); returns the iterations run.</summary>
        public static int Extract(float3x3 a, ref quaternion q, int maxIterations = DefaultMaxIterations, float tolerance = DefaultTolerance)
        {
            if (!Normalise(ref a)) return 0;
            int i = 0;
            for (; i < maxIterations; i++)
            {
                float3 omega = Step(a, q, out bool converged);
                if (converged) break;
                float angle = math.length(omega);
                if (!(angle > tolerance) || !math.isfinite(angle)) break;
                q = Rotate(q, omega, angle);
            }
            return i;
        }

        /// <summary>The paper's fixed-point iteration alone (linear convergence); returns the iterations run.</summary>
        public static int ExtractFixedPoint(float3x3 a, ref quaternion q, int maxIterations = DefaultMaxIterations, float tolerance = DefaultTolerance)
        {
            if (!Normalise(ref a)) return 0;
            int i = 0;
            for (; i < maxIterations; i++)
            {
                var r = new float3x3(q);
                float3 omega = Gradient(r, a) * (1f / (math.abs(Trace(r, a)) + Epsilon));
                float angle = math.length(omega);
                if (!(angle > tolerance) || !math.isfinite(angle)) break;
                q = Rotate(q, omega, angle);
            }
            return i;
        }

        /// <summary>g = sum_i r_i x a_i, the gradient of tr(R^T A) with respect to a rotation vector applied on the left.</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float3 Gradient(float3x3 r, float3x3 a) => math.cross(r.c0, a.c0) + math.cross(r.c1, a.c1) + math.cross(r.c2, a.c2);

        /// <summary>tr(R^T A) = sum_i r_i . a_i.</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float Trace(float3x3 r, float3x3 a) => math.dot(r.c0, a.c0) + math.dot(r.c1, a.c1) + math.dot(r.c2, a.c2);

        /// <summary>
        /// The step of <see cref="Extract"/> at R = R(q). Where the Hessian of tr(R^T A), H = t I - sym(A R^T) (from
        /// tr(exp(-[omega]) A R^T) to second order), is positive definite, the Newton step H^-1 g (trusted up to
        /// <see cref="TrustedStep"/>). Elsewhere, of three ascent candidates, the one that increases tr(R^T A) most: the
        /// Newton step with H shifted by Gershgorin's bound to definite (Levenberg-Marquardt), the Newton step along g with
        /// the curvature g . H g / |g|^2 (or <see cref="MaxStep"/> where that is not positive, near a saddle), and the
        /// paper's step g / (|t| + eps); all are clamped to MaxStep. Sets <paramref name="converged"/> at a maximum whose
        /// gradient is at float resolution (where H is near singular the step may never fall below the tolerance).
        /// </summary>
        public static float3 Step(float3x3 a, quaternion q, out bool converged)
        {
            var r = new float3x3(q);
            float t = Trace(r, a);
            float3 g = Gradient(r, a);
            float gl = math.length(g);
            float3x3 b = math.mul(a, math.transpose(r));
            float3x3 h = (b + math.transpose(b)) * -0.5f;
            h.c0.x += t;
            h.c1.y += t;
            h.c2.z += t;
            bool definite = IsPositiveDefinite(h, 1e-6f * math.abs(t));
            converged = definite && gl <= GradientResolution * (math.abs(t) + 1f);
            float3 best = Clamp(g * (1f / (math.abs(t) + Epsilon))); // where t ~ 0 the paper's step is a wild turn
            if (definite)
            {
                float3 newton = math.mul(math.inverse(h), g);
                float length = math.length(newton);
                if (length <= TrustedStep) return newton; // its gain, ~ |omega|^2, is below the float resolution of t
                return Ascends(a, q, Clamp(newton), t) > t ? Clamp(newton) : best;
            }
            if (!(gl > 0f)) return best;
            float bestTrace = Ascends(a, q, best, t);
            float3 n = g / gl;
            float curvature = math.dot(n, math.mul(h, n));
            Consider(a, q, n * (curvature > gl / MaxStep ? gl / curvature : MaxStep), t, ref best, ref bestTrace);
            float3 offDiagonal = new float3(math.abs(h.c1.x) + math.abs(h.c2.x), math.abs(h.c0.y) + math.abs(h.c2.y), math.abs(h.c0.z) + math.abs(h.c1.z));
            float mu = math.max(0f, -math.cmin(new float3(h.c0.x, h.c1.y, h.c2.z) - offDiagonal)) + 1e-3f * (math.abs(t) + Epsilon);
            h.c0.x += mu;
            h.c1.y += mu;
            h.c2.z += mu;
            Consider(a, q, Clamp(math.mul(math.inverse(h), g)), t, ref best, ref bestTrace);
            return best;
        }

        static void Consider(float3x3 a, quaternion q, float3 omega, float t, ref float3 best, ref float bestTrace)
        {
            float trace = Ascends(a, q, omega, t);
            if (trace > bestTrace)
            {
                best = omega;
                bestTrace = trace;
            }
        }

        /// <summary>tr(R^T A) after the step omega, or -infinity for a non-finite step.</summary>
        static float Ascends(float3x3 a, quaternion q, float3 omega, float t)
        {
            float length = math.length(omega);
            if (!math.isfinite(length)) return float.NegativeInfinity;
            return Trace(new float3x3(Rotate(q, omega, length)), a);
        }

        static float3 Clamp(float3 omega)
        {
            float length = math.length(omega);
            return length > MaxStep ? omega * (MaxStep / length) : omega;
        }

        static bool IsPositiveDefinite(float3x3 h, float floor) =>
            h.c0.x > floor && h.c0.x * h.c1.y - h.c1.x * h.c0.y > floor * floor && math.determinant(h) > floor * floor * floor;

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        static quaternion Rotate(quaternion q, float3 omega, float angle) =>
            angle > 0f ? math.normalize(math.mul(quaternion.AxisAngle(omega / angle, angle), q)) : q;

        static bool Normalise(ref float3x3 a)
        {
            float scale = math.cmax(math.max(math.abs(a.c0), math.max(math.abs(a.c1), math.abs(a.c2))));
            if (!(scale > 0f) || !math.isfinite(scale)) return false;
            a *= 1f / scale;
            return true;
        }
    }
}
