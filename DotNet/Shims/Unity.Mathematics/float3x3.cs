using System;
using System.Runtime.CompilerServices;

namespace Unity.Mathematics
{
    /// <summary>
    /// Shim of Unity.Mathematics.float3x3: column-major (c0, c1, c2). As in Unity, <c>*</c> between matrices is
    /// component-wise; the matrix product is <see cref="math.mul(float3x3, float3x3)"/>.
    /// </summary>
    [Serializable]
    public partial struct float3x3 : IEquatable<float3x3>
    {
        public float3 c0, c1, c2;
        public static readonly float3x3 identity = new float3x3(1f, 0f, 0f, 0f, 1f, 0f, 0f, 0f, 1f);
        public static readonly float3x3 zero;

        public float3x3(float3 c0, float3 c1, float3 c2) { this.c0 = c0; this.c1 = c1; this.c2 = c2; }

        /// <summary>Arguments in row-major order, as Unity's constructor takes them.</summary>
        public float3x3(float m00, float m01, float m02, float m10, float m11, float m12, float m20, float m21, float m22)
        {
            c0 = new float3(m00, m10, m20);
            c1 = new float3(m01, m11, m21);
            c2 = new float3(m02, m12, m22);
        }

        public float3x3(float v) { c0 = v; c1 = v; c2 = v; }

        /// <summary>The rotation matrix of a unit quaternion.</summary>
        public float3x3(quaternion q)
        {
            float4 v = q.value;
            float xx = v.x * v.x, yy = v.y * v.y, zz = v.z * v.z;
            float xy = v.x * v.y, xz = v.x * v.z, yz = v.y * v.z;
            float wx = v.w * v.x, wy = v.w * v.y, wz = v.w * v.z;
            c0 = new float3(1f - 2f * (yy + zz), 2f * (xy + wz), 2f * (xz - wy));
            c1 = new float3(2f * (xy - wz), 1f - 2f * (xx + zz), 2f * (yz + wx));
            c2 = new float3(2f * (xz + wy), 2f * (yz - wx), 1f - 2f * (xx + yy));
        }

        public static float3x3 operator +(float3x3 a, float3x3 b) => new float3x3(a.c0 + b.c0, a.c1 + b.c1, a.c2 + b.c2);
        public static float3x3 operator -(float3x3 a, float3x3 b) => new float3x3(a.c0 - b.c0, a.c1 - b.c1, a.c2 - b.c2);
        public static float3x3 operator *(float3x3 a, float3x3 b) => new float3x3(a.c0 * b.c0, a.c1 * b.c1, a.c2 * b.c2);
        public static float3x3 operator *(float3x3 a, float b) => new float3x3(a.c0 * b, a.c1 * b, a.c2 * b);
        public static float3x3 operator *(float a, float3x3 b) => new float3x3(a * b.c0, a * b.c1, a * b.c2);
        public static float3x3 operator /(float3x3 a, float b) => new float3x3(a.c0 / b, a.c1 / b, a.c2 / b);
        public static float3x3 operator -(float3x3 a) => new float3x3(-a.c0, -a.c1, -a.c2);

        public float3 this[int index]
        {
            get
            {
                if ((uint)index >= 3) throw new ArgumentException("index must be between[0...2]");
                return index == 0 ? c0 : index == 1 ? c1 : c2;
            }
            set
            {
                if ((uint)index >= 3) throw new ArgumentException("index must be between[0...2]");
                if (index == 0) c0 = value; else if (index == 1) c1 = value; else c2 = value;
            }
        }

        public bool Equals(float3x3 rhs) => c0.Equals(rhs.c0) && c1.Equals(rhs.c1) && c2.Equals(rhs.c2);
        public override bool Equals(object o) => o is float3x3 converted && Equals(converted);
        public override int GetHashCode() { unchecked { return (c0.GetHashCode() * 31 + c1.GetHashCode()) * 31 + c2.GetHashCode(); } }
        public override string ToString() => string.Format("float3x3({0}f, {1}f, {2}f,  {3}f, {4}f, {5}f,  {6}f, {7}f, {8}f)", c0.x, c1.x, c2.x, c0.y, c1.y, c2.y, c0.z, c1.z, c2.z);
    }

    public static partial class math
    {
        public static float3x3 float3x3(float3 c0, float3 c1, float3 c2) => new float3x3(c0, c1, c2);
        public static float3x3 float3x3(quaternion q) => new float3x3(q);

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float3 mul(float3x3 a, float3 b) => a.c0 * b.x + a.c1 * b.y + a.c2 * b.z;

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float3x3 mul(float3x3 a, float3x3 b) => new float3x3(mul(a, b.c0), mul(a, b.c1), mul(a, b.c2));

        public static float3x3 transpose(float3x3 v) => new float3x3(
            v.c0.x, v.c0.y, v.c0.z,
            v.c1.x, v.c1.y, v.c1.z,
            v.c2.x, v.c2.y, v.c2.z);

        public static float determinant(float3x3 m) => dot(m.c0, cross(m.c1, m.c2));

        /// <summary>Inverse by the adjugate; singular input gives non-finite entries, as in Unity.</summary>
        public static float3x3 inverse(float3x3 m)
        {
            float3 r0 = cross(m.c1, m.c2), r1 = cross(m.c2, m.c0), r2 = cross(m.c0, m.c1);
            float invDet = 1.0f / dot(m.c0, r0);
            return transpose(new float3x3(r0 * invDet, r1 * invDet, r2 * invDet));
        }
    }
}
