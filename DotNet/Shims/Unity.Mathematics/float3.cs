using System;
using System.Runtime.CompilerServices;

namespace Unity.Mathematics
{
    /// <summary>Shim of Unity.Mathematics.float3: 3 x float, component-wise operators as in Unity.Mathematics 1.3.</summary>
    [Serializable]
    public partial struct float3 : IEquatable<float3>, IFormattable
    {
        public float x, y, z;
        public static readonly float3 zero;
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public float3(float x, float y, float z) { this.x = x; this.y = y; this.z = z; }
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public float3(float v) { this.x = v; this.y = v; this.z = v; }
        public float3(float2 xy, float z) { x = xy.x; y = xy.y; this.z = z; }
        public static implicit operator float3(float v) => new float3(v);
        public static explicit operator int3(float3 v) => new int3((int)v.x, (int)v.y, (int)v.z);
        public static implicit operator float3(int3 v) => new float3(v.x, v.y, v.z);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static float3 operator +(float3 a, float3 b) => new float3(a.x + b.x, a.y + b.y, a.z + b.z);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static float3 operator +(float3 a, float b) => new float3(a.x + b, a.y + b, a.z + b);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static float3 operator +(float a, float3 b) => new float3(a + b.x, a + b.y, a + b.z);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static float3 operator -(float3 a, float3 b) => new float3(a.x - b.x, a.y - b.y, a.z - b.z);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static float3 operator -(float3 a, float b) => new float3(a.x - b, a.y - b, a.z - b);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static float3 operator -(float a, float3 b) => new float3(a - b.x, a - b.y, a - b.z);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static float3 operator *(float3 a, float3 b) => new float3(a.x * b.x, a.y * b.y, a.z * b.z);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static float3 operator *(float3 a, float b) => new float3(a.x * b, a.y * b, a.z * b);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static float3 operator *(float a, float3 b) => new float3(a * b.x, a * b.y, a * b.z);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static float3 operator /(float3 a, float3 b) => new float3(a.x / b.x, a.y / b.y, a.z / b.z);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static float3 operator /(float3 a, float b) => new float3(a.x / b, a.y / b, a.z / b);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static float3 operator /(float a, float3 b) => new float3(a / b.x, a / b.y, a / b.z);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static float3 operator %(float3 a, float3 b) => new float3(a.x % b.x, a.y % b.y, a.z % b.z);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static float3 operator %(float3 a, float b) => new float3(a.x % b, a.y % b, a.z % b);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static float3 operator %(float a, float3 b) => new float3(a % b.x, a % b.y, a % b.z);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static float3 operator -(float3 a) => new float3(-a.x, -a.y, -a.z);
        public static float3 operator +(float3 a) => a;
        public static bool3 operator <(float3 a, float3 b) => new bool3(a.x < b.x, a.y < b.y, a.z < b.z);
        public static bool3 operator <(float3 a, float b) => new bool3(a.x < b, a.y < b, a.z < b);
        public static bool3 operator <(float a, float3 b) => new bool3(a < b.x, a < b.y, a < b.z);
        public static bool3 operator <=(float3 a, float3 b) => new bool3(a.x <= b.x, a.y <= b.y, a.z <= b.z);
        public static bool3 operator <=(float3 a, float b) => new bool3(a.x <= b, a.y <= b, a.z <= b);
        public static bool3 operator <=(float a, float3 b) => new bool3(a <= b.x, a <= b.y, a <= b.z);
        public static bool3 operator >(float3 a, float3 b) => new bool3(a.x > b.x, a.y > b.y, a.z > b.z);
        public static bool3 operator >(float3 a, float b) => new bool3(a.x > b, a.y > b, a.z > b);
        public static bool3 operator >(float a, float3 b) => new bool3(a > b.x, a > b.y, a > b.z);
        public static bool3 operator >=(float3 a, float3 b) => new bool3(a.x >= b.x, a.y >= b.y, a.z >= b.z);
        public static bool3 operator >=(float3 a, float b) => new bool3(a.x >= b, a.y >= b, a.z >= b);
        public static bool3 operator >=(float a, float3 b) => new bool3(a >= b.x, a >= b.y, a >= b.z);
        public static bool3 operator ==(float3 a, float3 b) => new bool3(a.x == b.x, a.y == b.y, a.z == b.z);
        public static bool3 operator ==(float3 a, float b) => new bool3(a.x == b, a.y == b, a.z == b);
        public static bool3 operator ==(float a, float3 b) => new bool3(a == b.x, a == b.y, a == b.z);
        public static bool3 operator !=(float3 a, float3 b) => new bool3(a.x != b.x, a.y != b.y, a.z != b.z);
        public static bool3 operator !=(float3 a, float b) => new bool3(a.x != b, a.y != b, a.z != b);
        public static bool3 operator !=(float a, float3 b) => new bool3(a != b.x, a != b.y, a != b.z);
        public unsafe float this[int index]
        {
            get { if ((uint)index >= 3) throw new ArgumentException("index must be between[0...2]"); fixed (float3* a = &this) { return ((float*)a)[index]; } }
            set { if ((uint)index >= 3) throw new ArgumentException("index must be between[0...2]"); fixed (float* a = &x) { a[index] = value; } }
        }
        public float2 xy { [MethodImpl(MethodImplOptions.AggressiveInlining)] get => new float2(x, y); }
        public float2 xz { [MethodImpl(MethodImplOptions.AggressiveInlining)] get => new float2(x, z); }
        public float2 yx { [MethodImpl(MethodImplOptions.AggressiveInlining)] get => new float2(y, x); }
        public float2 yz { [MethodImpl(MethodImplOptions.AggressiveInlining)] get => new float2(y, z); }
        public float2 zx { [MethodImpl(MethodImplOptions.AggressiveInlining)] get => new float2(z, x); }
        public float2 zy { [MethodImpl(MethodImplOptions.AggressiveInlining)] get => new float2(z, y); }
        public float3 xzy { [MethodImpl(MethodImplOptions.AggressiveInlining)] get => new float3(x, z, y); }
        public float3 yxz { [MethodImpl(MethodImplOptions.AggressiveInlining)] get => new float3(y, x, z); }
        public float3 yzx { [MethodImpl(MethodImplOptions.AggressiveInlining)] get => new float3(y, z, x); }
        public float3 zxy { [MethodImpl(MethodImplOptions.AggressiveInlining)] get => new float3(z, x, y); }
        public float3 zyx { [MethodImpl(MethodImplOptions.AggressiveInlining)] get => new float3(z, y, x); }
        public bool Equals(float3 rhs) => x == rhs.x && y == rhs.y && z == rhs.z;
        public override bool Equals(object o) => o is float3 converted && Equals(converted);
        public override int GetHashCode() { unchecked { int h = 17; h = h * 31 + x.GetHashCode(); h = h * 31 + y.GetHashCode(); h = h * 31 + z.GetHashCode(); return h; } }
        public override string ToString() => string.Format("float3({0}f, {1}f, {2}f)", x, y, z);
        public string ToString(string format, IFormatProvider formatProvider) => string.Format("float3({0}, {1}, {2})", x.ToString(format, formatProvider)+"f", y.ToString(format, formatProvider)+"f", z.ToString(format, formatProvider)+"f");
    }

    public static partial class math
    {
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static float3 float3(float x, float y, float z) => new float3(x, y, z);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static float3 float3(float v) => new float3(v);
        public static float3 float3(float2 xy, float z) => new float3(xy, z);
    }
}
