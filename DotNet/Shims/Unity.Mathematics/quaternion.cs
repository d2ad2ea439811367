using System;
using System.Runtime.CompilerServices;

namespace Unity.Mathematics
{
    /// <summary>
    /// Shim of Unity.Mathematics.quaternion: value = (x, y, z, w), w the scalar part; <see cref="math.mul(quaternion, quaternion)"/>
    /// is the Hamilton product (apply b, then a), as in Unity.
    /// </summary>
    [Serializable]
    public partial struct quaternion : IEquatable<quaternion>
    {
        public float4 value;
        public static readonly quaternion identity = new quaternion(0f, 0f, 0f, 1f);

        [MethodImpl(MethodImplOptions.AggressiveInlining)] public quaternion(float x, float y, float z, float w) { value = new float4(x, y, z, w); }
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public quaternion(float4 value) { this.value = value; }
        public static implicit operator quaternion(float4 v) => new quaternion(v);

        /// <summary>The quaternion of an orthonormal rotation matrix (Shepperd's method, largest pivot).</summary>
        public quaternion(float3x3 m)
        {
            float3 u = m.c0, v = m.c1, w = m.c2;
            float trace = u.x + v.y + w.z;
            float4 q;
            if (trace > 0f)
            {
                float s = math.sqrt(trace + 1f) * 2f;
                q = new float4((v.z - w.y) / s, (w.x - u.z) / s, (u.y - v.x) / s, 0.25f * s);
            }
            else if (u.x > v.y && u.x > w.z)
            {
                float s = math.sqrt(1f + u.x - v.y - w.z) * 2f;
                q = new float4(0.25f * s, (v.x + u.y) / s, (w.x + u.z) / s, (v.z - w.y) / s);
            }
            else if (v.y > w.z)
            {
                float s = math.sqrt(1f + v.y - u.x - w.z) * 2f;
                q = new float4((v.x + u.y) / s, 0.25f * s, (w.y + v.z) / s, (w.x - u.z) / s);
            }
            else
            {
                float s = math.sqrt(1f + w.z - u.x - v.y) * 2f;
                q = new float4((w.x + u.z) / s, (w.y + v.z) / s, 0.25f * s, (u.y - v.x) / s);
            }
            value = math.normalize(q);
        }

        /// <summary>Rotation of <paramref name="angle"/> radians about a unit <paramref name="axis"/>.</summary>
        public static quaternion AxisAngle(float3 axis, float angle)
        {
            math.sincos(0.5f * angle, out float s, out float c);
            return new quaternion(new float4(axis * s, c));
        }

        public static quaternion RotateX(float angle) { math.sincos(0.5f * angle, out float s, out float c); return new quaternion(s, 0f, 0f, c); }
        public static quaternion RotateY(float angle) { math.sincos(0.5f * angle, out float s, out float c); return new quaternion(0f, s, 0f, c); }
        public static quaternion RotateZ(float angle) { math.sincos(0.5f * angle, out float s, out float c); return new quaternion(0f, 0f, s, c); }

        /// <summary>Euler angles in radians applied in <paramref name="order"/> (default ZXY: z first, then x, then y).</summary>
        public static quaternion Euler(float3 xyz, math.RotationOrder order = math.RotationOrder.ZXY)
        {
            quaternion x = RotateX(xyz.x), y = RotateY(xyz.y), z = RotateZ(xyz.z);
            switch (order)
            {
                case math.RotationOrder.XYZ: return math.mul(z, math.mul(y, x));
                case math.RotationOrder.XZY: return math.mul(y, math.mul(z, x));
                case math.RotationOrder.YXZ: return math.mul(z, math.mul(x, y));
                case math.RotationOrder.YZX: return math.mul(x, math.mul(z, y));
                case math.RotationOrder.ZYX: return math.mul(x, math.mul(y, z));
                default: return math.mul(y, math.mul(x, z));
            }
        }

        public static quaternion EulerZXY(float3 xyz) => Euler(xyz, math.RotationOrder.ZXY);
        public static quaternion EulerXYZ(float3 xyz) => Euler(xyz, math.RotationOrder.XYZ);

        public bool Equals(quaternion x) => value.Equals(x.value);
        public override bool Equals(object o) => o is quaternion converted && Equals(converted);
        public override int GetHashCode() => value.GetHashCode();
        public override string ToString() => string.Format("quaternion({0}f, {1}f, {2}f, {3}f)", value.x, value.y, value.z, value.w);
    }

    public static partial class math
    {
        /// <summary>Order in which Euler rotations are applied (first letter first).</summary>
        public enum RotationOrder : byte { XYZ, XZY, YXZ, YZX, ZXY, ZYX, Default = ZXY }

        public static quaternion quaternion(float x, float y, float z, float w) => new quaternion(x, y, z, w);
        public static quaternion quaternion(float4 value) => new quaternion(value);
        public static quaternion quaternion(float3x3 m) => new quaternion(m);

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static quaternion mul(quaternion a, quaternion b)
        {
            float4 p = a.value, q = b.value;
            return new quaternion(
                p.w * q.x + p.x * q.w + p.y * q.z - p.z * q.y,
                p.w * q.y - p.x * q.z + p.y * q.w + p.z * q.x,
                p.w * q.z + p.x * q.y - p.y * q.x + p.z * q.w,
                p.w * q.w - p.x * q.x - p.y * q.y - p.z * q.z);
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float3 rotate(quaternion q, float3 v)
        {
            float3 u = q.value.xyz;
            float3 t = 2f * cross(u, v);
            return v + q.value.w * t + cross(u, t);
        }

        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static float3 mul(quaternion q, float3 v) => rotate(q, v);
        public static quaternion conjugate(quaternion q) => new quaternion(-q.value.x, -q.value.y, -q.value.z, q.value.w);
        public static quaternion inverse(quaternion q) { float4 x = q.value; return new quaternion(rcp(dot(x, x)) * new float4(-x.x, -x.y, -x.z, x.w)); }
        public static float dot(quaternion a, quaternion b) => dot(a.value, b.value);
        public static float length(quaternion q) => length(q.value);
        public static float lengthsq(quaternion q) => lengthsq(q.value);
        public static quaternion normalize(quaternion q) => new quaternion(normalize(q.value));
        public static quaternion normalizesafe(quaternion q) => new quaternion(normalizesafe(q.value, Mathematics.quaternion.identity.value));
        public static quaternion normalizesafe(quaternion q, quaternion defaultvalue) => new quaternion(normalizesafe(q.value, defaultvalue.value));

        /// <summary>Normalized linear interpolation along the shorter arc is Unity's nlerp only when dot &gt;= 0; like Unity, no sign flip.</summary>
        public static quaternion nlerp(quaternion q1, quaternion q2, float t) => normalize(new quaternion(q1.value + t * (q2.value - q1.value)));

        public static quaternion slerp(quaternion q1, quaternion q2, float t)
        {
            float dt = dot(q1, q2);
            if (dt < 0f) { dt = -dt; q2 = new quaternion(-q2.value); }
            if (dt < 0.9995f)
            {
                float angle = acos(dt);
                float s = rsqrt(1f - dt * dt);
                float w1 = sin(angle * (1f - t)) * s;
                float w2 = sin(angle * t) * s;
                return new quaternion(q1.value * w1 + q2.value * w2);
            }
            return nlerp(q1, q2, t);
        }

        /// <summary>The angle in radians between two unit quaternions' rotations.</summary>
        public static float angle(quaternion q1, quaternion q2)
        {
            float diff = asin(min(1f, length(normalize(mul(conjugate(q1), q2)).value.xyz)));
            return diff + diff;
        }
    }
}
