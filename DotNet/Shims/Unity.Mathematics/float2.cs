using System;
using System.Runtime.CompilerServices;

namespace Unity.Mathematics
{
    /// <summary>Shim of Unity.Mathematics.float2: 2 x float, component-wise operators as in Unity.Mathematics 1.3.</summary>
    [Serializable]
    public partial struct float2 : IEquatable<float2>, IFormattable
    {
        public float x, y;
        public static readonly float2 zero;
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public float2(float x, float y) { this.x = x; this.y = y; }
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public float2(float v) { this.x = v; this.y = v; }
        public static implicit operator float2(float v) => new float2(v);
        public static explicit operator int2(float2 v) => new int2((int)v.x, (int)v.y);
        public static implicit operator float2(int2 v) => new float2(v.x, v.y);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static float2 operator +(float2 a, float2 b) => new float2(a.x + b.x, a.y + b.y);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static float2 operator +(float2 a, float b) => new float2(a.x + b, a.y + b);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static float2 operator +(float a, float2 b) => new float2(a + b.x, a + b.y);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static float2 operator -(float2 a, float2 b) => new float2(a.x - b.x, a.y - b.y);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static float2 operator -(float2 a, float b) => new float2(a.x - b, a.y - b);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static float2 operator -(float a, float2 b) => new float2(a - b.x, a - b.y);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static float2 operator *(float2 a, float2 b) => new float2(a.x * b.x, a.y * b.y);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static float2 operator *(float2 a, float b) => new float2(a.x * b, a.y * b);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static float2 operator *(float a, float2 b) => new float2(a * b.x, a * b.y);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static float2 operator /(float2 a, float2 b) => new float2(a.x / b.x, a.y / b.y);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static float2 operator /(float2 a, float b) => new float2(a.x / b, a.y / b);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static float2 operator /(float a, float2 b) => new float2(a / b.x, a / b.y);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static float2 operator %(float2 a, float2 b) => new float2(a.x % b.x, a.y % b.y);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static float2 operator %(float2 a, float b) => new float2(a.x % b, a.y % b);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static float2 operator %(float a, float2 b) => new float2(a % b.x, a % b.y);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static float2 operator -(float2 a) => new float2(-a.x, -a.y);
        public static float2 operator +(float2 a) => a;
        public static bool2 operator <(float2 a, float2 b) => new bool2(a.x < b.x, a.y < b.y);
        public static bool2 operator <(float2 a, float b) => new bool2(a.x < b, a.y < b);
        public static bool2 operator <(float a, float2 b) => new bool2(a < b.x, a < b.y);
        public static bool2 operator <=(float2 a, float2 b) => new bool2(a.x <= b.x, a.y <= b.y);
        public static bool2 operator <=(float2 a, float b) => new bool2(a.x <= b, a.y <= b);
        public static bool2 operator <=(float a, float2 b) => new bool2(a <= b.x, a <= b.y);
        public static bool2 operator >(float2 a, float2 b) => new bool2(a.x > b.x, a.y > b.y);
        public static bool2 operator >(float2 a, float b) => new bool2(a.x > b, a.y > b);
        public static bool2 operator >(float a, float2 b) => new bool2(a > b.x, a > b.y);
        public static bool2 operator >=(float2 a, float2 b) => new bool2(a.x >= b.x, a.y >= b.y);
        public static bool2 operator >=(float2 a, float b) => new bool2(a.x >= b, a.y >= b);
        public static bool2 operator >=(float a, float2 b) => new bool2(a >= b.x, a >= b.y);
        public static bool2 operator ==(float2 a, float2 b) => new bool2(a.x == b.x, a.y == b.y);
        public static bool2 operator ==(float2 a, float b) => new bool2(a.x == b, a.y == b);
        public static bool2 operator ==(float a, float2 b) => new bool2(a == b.x, a == b.y);
        public static bool2 operator !=(float2 a, float2 b) => new bool2(a.x != b.x, a.y != b.y);
        public static bool2 operator !=(float2 a, float b) => new bool2(a.x != b, a.y != b);
        public static bool2 operator !=(float a, float2 b) => new bool2(a != b.x, a != b.y);
        public unsafe float this[int index]
        {
            get { if ((uint)index >= 2) throw new ArgumentException("index must be between[0...1]"); fixed (float2* a = &this) { return ((float*)a)[index]; } }
            set { if ((uint)index >= 2) throw new ArgumentException("index must be between[0...1]"); fixed (float* a = &x) { a[index] = value; } }
        }
        public float2 yx { [MethodImpl(MethodImplOptions.AggressiveInlining)] get => new float2(y, x); }
        public bool Equals(float2 rhs) => x == rhs.x && y == rhs.y;
        public override bool Equals(object o) => o is float2 converted && Equals(converted);
        public override int GetHashCode() { unchecked { int h = 17; h = h * 31 + x.GetHashCode(); h = h * 31 + y.GetHashCode(); return h; } }
        public override string ToString() => string.Format("float2({0}f, {1}f)", x, y);
        public string ToString(string format, IFormatProvider formatProvider) => string.Format("float2({0}, {1})", x.ToString(format, formatProvider)+"f", y.ToString(format, formatProvider)+"f");
    }

    public static partial class math
    {
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static float2 float2(float x, float y) => new float2(x, y);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static float2 float2(float v) => new float2(v);
    }
}
