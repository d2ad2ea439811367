using System;
using System.Runtime.CompilerServices;

namespace Unity.Mathematics
{
    /// <summary>Shim of Unity.Mathematics.int3: 3 x int, component-wise operators as in Unity.Mathematics 1.3.</summary>
    [Serializable]
    public partial struct int3 : IEquatable<int3>, IFormattable
    {
        public int x, y, z;
        public static readonly int3 zero;
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public int3(int x, int y, int z) { this.x = x; this.y = y; this.z = z; }
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public int3(int v) { this.x = v; this.y = v; this.z = v; }
        public int3(int2 xy, int z) { x = xy.x; y = xy.y; this.z = z; }
        public static implicit operator int3(int v) => new int3(v);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static int3 operator +(int3 a, int3 b) => new int3(a.x + b.x, a.y + b.y, a.z + b.z);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static int3 operator +(int3 a, int b) => new int3(a.x + b, a.y + b, a.z + b);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static int3 operator +(int a, int3 b) => new int3(a + b.x, a + b.y, a + b.z);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static int3 operator -(int3 a, int3 b) => new int3(a.x - b.x, a.y - b.y, a.z - b.z);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static int3 operator -(int3 a, int b) => new int3(a.x - b, a.y - b, a.z - b);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static int3 operator -(int a, int3 b) => new int3(a - b.x, a - b.y, a - b.z);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static int3 operator *(int3 a, int3 b) => new int3(a.x * b.x, a.y * b.y, a.z * b.z);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static int3 operator *(int3 a, int b) => new int3(a.x * b, a.y * b, a.z * b);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static int3 operator *(int a, int3 b) => new int3(a * b.x, a * b.y, a * b.z);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static int3 operator /(int3 a, int3 b) => new int3(a.x / b.x, a.y / b.y, a.z / b.z);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static int3 operator /(int3 a, int b) => new int3(a.x / b, a.y / b, a.z / b);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static int3 operator /(int a, int3 b) => new int3(a / b.x, a / b.y, a / b.z);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static int3 operator %(int3 a, int3 b) => new int3(a.x % b.x, a.y % b.y, a.z % b.z);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static int3 operator %(int3 a, int b) => new int3(a.x % b, a.y % b, a.z % b);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static int3 operator %(int a, int3 b) => new int3(a % b.x, a % b.y, a % b.z);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static int3 operator -(int3 a) => new int3(-a.x, -a.y, -a.z);
        public static int3 operator +(int3 a) => a;
        public static bool3 operator <(int3 a, int3 b) => new bool3(a.x < b.x, a.y < b.y, a.z < b.z);
        public static bool3 operator <(int3 a, int b) => new bool3(a.x < b, a.y < b, a.z < b);
        public static bool3 operator <(int a, int3 b) => new bool3(a < b.x, a < b.y, a < b.z);
        public static bool3 operator <=(int3 a, int3 b) => new bool3(a.x <= b.x, a.y <= b.y, a.z <= b.z);
        public static bool3 operator <=(int3 a, int b) => new bool3(a.x <= b, a.y <= b, a.z <= b);
        public static bool3 operator <=(int a, int3 b) => new bool3(a <= b.x, a <= b.y, a <= b.z);
        public static bool3 operator >(int3 a, int3 b) => new bool3(a.x > b.x, a.y > b.y, a.z > b.z);
        public static bool3 operator >(int3 a, int b) => new bool3(a.x > b, a.y > b, a.z > b);
        public static bool3 operator >(int a, int3 b) => new bool3(a > b.x, a > b.y, a > b.z);
        public static bool3 operator >=(int3 a, int3 b) => new bool3(a.x >= b.x, a.y >= b.y, a.z >= b.z);
        public static bool3 operator >=(int3 a, int b) => new bool3(a.x >= b, a.y >= b, a.z >= b);
        public static bool3 operator >=(int a, int3 b) => new bool3(a >= b.x, a >= b.y, a >= b.z);
        public static bool3 operator ==(int3 a, int3 b) => new bool3(a.x == b.x, a.y == b.y, a.z == b.z);
        public static bool3 operator ==(int3 a, int b) => new bool3(a.x == b, a.y == b, a.z == b);
        public static bool3 operator ==(int a, int3 b) => new bool3(a == b.x, a == b.y, a == b.z);
        public static bool3 operator !=(int3 a, int3 b) => new bool3(a.x != b.x, a.y != b.y, a.z != b.z);
        public static bool3 operator !=(int3 a, int b) => new bool3(a.x != b, a.y != b, a.z != b);
        public static bool3 operator !=(int a, int3 b) => new bool3(a != b.x, a != b.y, a != b.z);
        public unsafe int this[int index]
        {
            get { if ((uint)index >= 3) throw new ArgumentException("index must be between[0...2]"); fixed (int3* a = &this) { return ((int*)a)[index]; } }
            set { if ((uint)index >= 3) throw new ArgumentException("index must be between[0...2]"); fixed (int* a = &x) { a[index] = value; } }
        }
        public int2 xy { [MethodImpl(MethodImplOptions.AggressiveInlining)] get => new int2(x, y); }
        public int2 xz { [MethodImpl(MethodImplOptions.AggressiveInlining)] get => new int2(x, z); }
        public int2 yx { [MethodImpl(MethodImplOptions.AggressiveInlining)] get => new int2(y, x); }
        public int2 yz { [MethodImpl(MethodImplOptions.AggressiveInlining)] get => new int2(y, z); }
        public int2 zx { [MethodImpl(MethodImplOptions.AggressiveInlining)] get => new int2(z, x); }
        public int2 zy { [MethodImpl(MethodImplOptions.AggressiveInlining)] get => new int2(z, y); }
        public int3 xzy { [MethodImpl(MethodImplOptions.AggressiveInlining)] get => new int3(x, z, y); }
        public int3 yxz { [MethodImpl(MethodImplOptions.AggressiveInlining)] get => new int3(y, x, z); }
        public int3 yzx { [MethodImpl(MethodImplOptions.AggressiveInlining)] get => new int3(y, z, x); }
        public int3 zxy { [MethodImpl(MethodImplOptions.AggressiveInlining)] get => new int3(z, x, y); }
        public int3 zyx { [MethodImpl(MethodImplOptions.AggressiveInlining)] get => new int3(z, y, x); }
        public bool Equals(int3 rhs) => x == rhs.x && y == rhs.y && z == rhs.z;
        public override bool Equals(object o) => o is int3 converted && Equals(converted);
        public override int GetHashCode() { unchecked { int h = 17; h = h * 31 + x.GetHashCode(); h = h * 31 + y.GetHashCode(); h = h * 31 + z.GetHashCode(); return h; } }
        public override string ToString() => string.Format("int3({0}, {1}, {2})", x, y, z);
        public string ToString(string format, IFormatProvider formatProvider) => string.Format("int3({0}, {1}, {2})", x.ToString(format, formatProvider), y.ToString(format, formatProvider), z.ToString(format, formatProvider));
    }

    public static partial class math
    {
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static int3 int3(int x, int y, int z) => new int3(x, y, z);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static int3 int3(int v) => new int3(v);
        public static int3 int3(int2 xy, int z) => new int3(xy, z);
    }
}
