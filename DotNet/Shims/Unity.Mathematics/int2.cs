using System;
using System.Runtime.CompilerServices;

namespace Unity.Mathematics
{
    /// <summary>Shim of Unity.Mathematics.int2: 2 x int, component-wise operators as in Unity.Mathematics 1.3.</summary>
    [Serializable]
    public partial struct int2 : IEquatable<int2>, IFormattable
    {
        public int x, y;
        public static readonly int2 zero;
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public int2(int x, int y) { this.x = x; this.y = y; }
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public int2(int v) { this.x = v; this.y = v; }
        public static implicit operator int2(int v) => new int2(v);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static int2 operator +(int2 a, int2 b) => new int2(a.x + b.x, a.y + b.y);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static int2 operator +(int2 a, int b) => new int2(a.x + b, a.y + b);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static int2 operator +(int a, int2 b) => new int2(a + b.x, a + b.y);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static int2 operator -(int2 a, int2 b) => new int2(a.x - b.x, a.y - b.y);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static int2 operator -(int2 a, int b) => new int2(a.x - b, a.y - b);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static int2 operator -(int a, int2 b) => new int2(a - b.x, a - b.y);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static int2 operator *(int2 a, int2 b) => new int2(a.x * b.x, a.y * b.y);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static int2 operator *(int2 a, int b) => new int2(a.x * b, a.y * b);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static int2 operator *(int a, int2 b) => new int2(a * b.x, a * b.y);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static int2 operator /(int2 a, int2 b) => new int2(a.x / b.x, a.y / b.y);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static int2 operator /(int2 a, int b) => new int2(a.x / b, a.y / b);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static int2 operator /(int a, int2 b) => new int2(a / b.x, a / b.y);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static int2 operator %(int2 a, int2 b) => new int2(a.x % b.x, a.y % b.y);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static int2 operator %(int2 a, int b) => new int2(a.x % b, a.y % b);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static int2 operator %(int a, int2 b) => new int2(a % b.x, a % b.y);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static int2 operator -(int2 a) => new int2(-a.x, -a.y);
        public static int2 operator +(int2 a) => a;
        public static bool2 operator <(int2 a, int2 b) => new bool2(a.x < b.x, a.y < b.y);
        public static bool2 operator <(int2 a, int b) => new bool2(a.x < b, a.y < b);
        public static bool2 operator <(int a, int2 b) => new bool2(a < b.x, a < b.y);
        public static bool2 operator <=(int2 a, int2 b) => new bool2(a.x <= b.x, a.y <= b.y);
        public static bool2 operator <=(int2 a, int b) => new bool2(a.x <= b, a.y <= b);
        public static bool2 operator <=(int a, int2 b) => new bool2(a <= b.x, a <= b.y);
        public static bool2 operator >(int2 a, int2 b) => new bool2(a.x > b.x, a.y > b.y);
        public static bool2 operator >(int2 a, int b) => new bool2(a.x > b, a.y > b);
        public static bool2 operator >(int a, int2 b) => new bool2(a > b.x, a > b.y);
        public static bool2 operator >=(int2 a, int2 b) => new bool2(a.x >= b.x, a.y >= b.y);
        public static bool2 operator >=(int2 a, int b) => new bool2(a.x >= b, a.y >= b);
        public static bool2 operator >=(int a, int2 b) => new bool2(a >= b.x, a >= b.y);
        public static bool2 operator ==(int2 a, int2 b) => new bool2(a.x == b.x, a.y == b.y);
        public static bool2 operator ==(int2 a, int b) => new bool2(a.x == b, a.y == b);
        public static bool2 operator ==(int a, int2 b) => new bool2(a == b.x, a == b.y);
        public static bool2 operator !=(int2 a, int2 b) => new bool2(a.x != b.x, a.y != b.y);
        public static bool2 operator !=(int2 a, int b) => new bool2(a.x != b, a.y != b);
        public static bool2 operator !=(int a, int2 b) => new bool2(a != b.x, a != b.y);
        public unsafe int this[int index]
        {
            get { if ((uint)index >= 2) throw new ArgumentException("index must be between[0...1]"); fixed (int2* a = &this) { return ((int*)a)[index]; } }
            set { if ((uint)index >= 2) throw new ArgumentException("index must be between[0...1]"); fixed (int* a = &x) { a[index] = value; } }
        }
        public int2 yx { [MethodImpl(MethodImplOptions.AggressiveInlining)] get => new int2(y, x); }
        public bool Equals(int2 rhs) => x == rhs.x && y == rhs.y;
        public override bool Equals(object o) => o is int2 converted && Equals(converted);
        public override int GetHashCode() { unchecked { int h = 17; h = h * 31 + x.GetHashCode(); h = h * 31 + y.GetHashCode(); return h; } }
        public override string ToString() => string.Format("int2({0}, {1})", x, y);
        public string ToString(string format, IFormatProvider formatProvider) => string.Format("int2({0}, {1})", x.ToString(format, formatProvider), y.ToString(format, formatProvider));
    }

    public static partial class math
    {
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static int2 int2(int x, int y) => new int2(x, y);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static int2 int2(int v) => new int2(v);
    }
}
