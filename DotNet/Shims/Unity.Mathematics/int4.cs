using System;
using System.Runtime.CompilerServices;

namespace Unity.Mathematics
{
    /// <summary>Shim of Unity.Mathematics.int4: 4 x int, component-wise operators as in Unity.Mathematics 1.3.</summary>
    [Serializable]
    public partial struct int4 : IEquatable<int4>, IFormattable
    {
        public int x, y, z, w;
        public static readonly int4 zero;
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public int4(int x, int y, int z, int w) { this.x = x; this.y = y; this.z = z; this.w = w; }
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public int4(int v) { this.x = v; this.y = v; this.z = v; this.w = v; }
        public int4(int3 xyz, int w) { x = xyz.x; y = xyz.y; z = xyz.z; this.w = w; }
        public int4(int2 xy, int2 zw) { x = xy.x; y = xy.y; z = zw.x; w = zw.y; }
        public static implicit operator int4(int v) => new int4(v);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static int4 operator +(int4 a, int4 b) => new int4(a.x + b.x, a.y + b.y, a.z + b.z, a.w + b.w);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static int4 operator +(int4 a, int b) => new int4(a.x + b, a.y + b, a.z + b, a.w + b);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static int4 operator +(int a, int4 b) => new int4(a + b.x, a + b.y, a + b.z, a + b.w);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static int4 operator -(int4 a, int4 b) => new int4(a.x - b.x, a.y - b.y, a.z - b.z, a.w - b.w);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static int4 operator -(int4 a, int b) => new int4(a.x - b, a.y - b, a.z - b, a.w - b);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static int4 operator -(int a, int4 b) => new int4(a - b.x, a - b.y, a - b.z, a - b.w);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static int4 operator *(int4 a, int4 b) => new int4(a.x * b.x, a.y * b.y, a.z * b.z, a.w * b.w);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static int4 operator *(int4 a, int b) => new int4(a.x * b, a.y * b, a.z * b, a.w * b);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static int4 operator *(int a, int4 b) => new int4(a * b.x, a * b.y, a * b.z, a * b.w);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static int4 operator /(int4 a, int4 b) => new int4(a.x / b.x, a.y / b.y, a.z / b.z, a.w / b.w);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static int4 operator /(int4 a, int b) => new int4(a.x / b, a.y / b, a.z / b, a.w / b);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static int4 operator /(int a, int4 b) => new int4(a / b.x, a / b.y, a / b.z, a / b.w);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static int4 operator %(int4 a, int4 b) => new int4(a.x % b.x, a.y % b.y, a.z % b.z, a.w % b.w);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static int4 operator %(int4 a, int b) => new int4(a.x % b, a.y % b, a.z % b, a.w % b);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static int4 operator %(int a, int4 b) => new int4(a % b.x, a % b.y, a % b.z, a % b.w);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static int4 operator -(int4 a) => new int4(-a.x, -a.y, -a.z, -a.w);
        public static int4 operator +(int4 a) => a;
        public static bool4 operator <(int4 a, int4 b) => new bool4(a.x < b.x, a.y < b.y, a.z < b.z, a.w < b.w);
        public static bool4 operator <(int4 a, int b) => new bool4(a.x < b, a.y < b, a.z < b, a.w < b);
        public static bool4 operator <(int a, int4 b) => new bool4(a < b.x, a < b.y, a < b.z, a < b.w);
        public static bool4 operator <=(int4 a, int4 b) => new bool4(a.x <= b.x, a.y <= b.y, a.z <= b.z, a.w <= b.w);
        public static bool4 operator <=(int4 a, int b) => new bool4(a.x <= b, a.y <= b, a.z <= b, a.w <= b);
        public static bool4 operator <=(int a, int4 b) => new bool4(a <= b.x, a <= b.y, a <= b.z, a <= b.w);
        public static bool4 operator >(int4 a, int4 b) => new bool4(a.x > b.x, a.y > b.y, a.z > b.z, a.w > b.w);
        public static bool4 operator >(int4 a, int b) => new bool4(a.x > b, a.y > b, a.z > b, a.w > b);
        public static bool4 operator >(int a, int4 b) => new bool4(a > b.x, a > b.y, a > b.z, a > b.w);
        public static bool4 operator >=(int4 a, int4 b) => new bool4(a.x >= b.x, a.y >= b.y, a.z >= b.z, a.w >= b.w);
        public static bool4 operator >=(int4 a, int b) => new bool4(a.x >= b, a.y >= b, a.z >= b, a.w >= b);
        public static bool4 operator >=(int a, int4 b) => new bool4(a >= b.x, a >= b.y, a >= b.z, a >= b.w);
        public static bool4 operator ==(int4 a, int4 b) => new bool4(a.x == b.x, a.y == b.y, a.z == b.z, a.w == b.w);
        public static bool4 operator ==(int4 a, int b) => new bool4(a.x == b, a.y == b, a.z == b, a.w == b);
        public static bool4 operator ==(int a, int4 b) => new bool4(a == b.x, a == b.y, a == b.z, a == b.w);
        public static bool4 operator !=(int4 a, int4 b) => new bool4(a.x != b.x, a.y != b.y, a.z != b.z, a.w != b.w);
        public static bool4 operator !=(int4 a, int b) => new bool4(a.x != b, a.y != b, a.z != b, a.w != b);
        public static bool4 operator !=(int a, int4 b) => new bool4(a != b.x, a != b.y, a != b.z, a != b.w);
        public unsafe int this[int index]
        {
            get { if ((uint)index >= 4) throw new ArgumentException("index must be between[0...3]"); fixed (int4* a = &this) { return ((int*)a)[index]; } }
            set { if ((uint)index >= 4) throw new ArgumentException("index must be between[0...3]"); fixed (int* a = &x) { a[index] = value; } }
        }
        public int2 xy { [MethodImpl(MethodImplOptions.AggressiveInlining)] get => new int2(x, y); }
        public int2 xz { [MethodImpl(MethodImplOptions.AggressiveInlining)] get => new int2(x, z); }
        public int2 xw { [MethodImpl(MethodImplOptions.AggressiveInlining)] get => new int2(x, w); }
        public int2 yx { [MethodImpl(MethodImplOptions.AggressiveInlining)] get => new int2(y, x); }
        public int2 yz { [MethodImpl(MethodImplOptions.AggressiveInlining)] get => new int2(y, z); }
        public int2 yw { [MethodImpl(MethodImplOptions.AggressiveInlining)] get => new int2(y, w); }
        public int2 zx { [MethodImpl(MethodImplOptions.AggressiveInlining)] get => new int2(z, x); }
        public int2 zy { [MethodImpl(MethodImplOptions.AggressiveInlining)] get => new int2(z, y); }
        public int2 zw { [MethodImpl(MethodImplOptions.AggressiveInlining)] get => new int2(z, w); }
        public int2 wx { [MethodImpl(MethodImplOptions.AggressiveInlining)] get => new int2(w, x); }
        public int2 wy { [MethodImpl(MethodImplOptions.AggressiveInlining)] get => new int2(w, y); }
        public int2 wz { [MethodImpl(MethodImplOptions.AggressiveInlining)] get => new int2(w, z); }
        public int3 xyw { [MethodImpl(MethodImplOptions.AggressiveInlining)] get => new int3(x, y, w); }
        public int3 xzy { [MethodImpl(MethodImplOptions.AggressiveInlining)] get => new int3(x, z, y); }
        public int3 xzw { [MethodImpl(MethodImplOptions.AggressiveInlining)] get => new int3(x, z, w); }
        public int3 xwy { [MethodImpl(MethodImplOptions.AggressiveInlining)] get => new int3(x, w, y); }
        public int3 xwz { [MethodImpl(MethodImplOptions.AggressiveInlining)] get => new int3(x, w, z); }
        public int3 yxz { [MethodImpl(MethodImplOptions.AggressiveInlining)] get => new int3(y, x, z); }
        public int3 yxw { [MethodImpl(MethodImplOptions.AggressiveInlining)] get => new int3(y, x, w); }
        public int3 yzx { [MethodImpl(MethodImplOptions.AggressiveInlining)] get => new int3(y, z, x); }
        public int3 yzw { [MethodImpl(MethodImplOptions.AggressiveInlining)] get => new int3(y, z, w); }
        public int3 ywx { [MethodImpl(MethodImplOptions.AggressiveInlining)] get => new int3(y, w, x); }
        public int3 ywz { [MethodImpl(MethodImplOptions.AggressiveInlining)] get => new int3(y, w, z); }
        public int3 zxy { [MethodImpl(MethodImplOptions.AggressiveInlining)] get => new int3(z, x, y); }
        public int3 zxw { [MethodImpl(MethodImplOptions.AggressiveInlining)] get => new int3(z, x, w); }
        public int3 zyx { [MethodImpl(MethodImplOptions.AggressiveInlining)] get => new int3(z, y, x); }
        public int3 zyw { [MethodImpl(MethodImplOptions.AggressiveInlining)] get => new int3(z, y, w); }
        public int3 zwx { [MethodImpl(MethodImplOptions.AggressiveInlining)] get => new int3(z, w, x); }
        public int3 zwy { [MethodImpl(MethodImplOptions.AggressiveInlining)] get => new int3(z, w, y); }
        public int3 wxy { [MethodImpl(MethodImplOptions.AggressiveInlining)] get => new int3(w, x, y); }
        public int3 wxz { [MethodImpl(MethodImplOptions.AggressiveInlining)] get => new int3(w, x, z); }
        public int3 wyx { [MethodImpl(MethodImplOptions.AggressiveInlining)] get => new int3(w, y, x); }
        public int3 wyz { [MethodImpl(MethodImplOptions.AggressiveInlining)] get => new int3(w, y, z); }
        public int3 wzx { [MethodImpl(MethodImplOptions.AggressiveInlining)] get => new int3(w, z, x); }
        public int3 wzy { [MethodImpl(MethodImplOptions.AggressiveInlining)] get => new int3(w, z, y); }
        public int3 xyz { get => new int3(x, y, z); set { x = value.x; y = value.y; z = value.z; } }
        public bool Equals(int4 rhs) => x == rhs.x && y == rhs.y && z == rhs.z && w == rhs.w;
        public override bool Equals(object o) => o is int4 converted && Equals(converted);
        public override int GetHashCode() { unchecked { int h = 17; h = h * 31 + x.GetHashCode(); h = h * 31 + y.GetHashCode(); h = h * 31 + z.GetHashCode(); h = h * 31 + w.GetHashCode(); return h; } }
        public override string ToString() => string.Format("int4({0}, {1}, {2}, {3})", x, y, z, w);
        public string ToString(string format, IFormatProvider formatProvider) => string.Format("int4({0}, {1}, {2}, {3})", x.ToString(format, formatProvider), y.ToString(format, formatProvider), z.ToString(format, formatProvider), w.ToString(format, formatProvider));
    }

    public static partial class math
    {
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static int4 int4(int x, int y, int z, int w) => new int4(x, y, z, w);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static int4 int4(int v) => new int4(v);
        public static int4 int4(int3 xyz, int w) => new int4(xyz, w);
    }
}
