using System;
using System.Runtime.CompilerServices;

namespace Unity.Mathematics
{
    /// <summary>
    /// Shim of Unity.Mathematics.double3: 3 x double with the component-wise operators of Unity.Mathematics 1.3
    /// (double3.gen.cs), its indexer, the implicit conversion from float3 and the explicit one to float3 (float3.gen.cs), and the math
    /// functions the package uses.
    /// </summary>
    [Serializable]
    public partial struct double3 : IEquatable<double3>, IFormattable
    {
        public double x, y, z;
        public static readonly double3 zero;
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public double3(double x, double y, double z) { this.x = x; this.y = y; this.z = z; }
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public double3(double v) { x = v; y = v; z = v; }
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public double3(float3 v) { x = v.x; y = v.y; z = v.z; }
        public static implicit operator double3(double v) => new double3(v);
        public static implicit operator double3(float3 v) => new double3(v);
        /// <summary>Component by index (0 x, 1 y, 2 z), as Unity.Mathematics' double3 indexer, with its range check.</summary>
        public unsafe double this[int index]
        {
            get { if ((uint)index >= 3) throw new ArgumentException("index must be between[0...2]"); fixed (double3* a = &this) { return ((double*)a)[index]; } }
            set { if ((uint)index >= 3) throw new ArgumentException("index must be between[0...2]"); fixed (double* a = &x) { a[index] = value; } }
        }
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static double3 operator +(double3 a, double3 b) => new double3(a.x + b.x, a.y + b.y, a.z + b.z);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static double3 operator -(double3 a, double3 b) => new double3(a.x - b.x, a.y - b.y, a.z - b.z);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static double3 operator *(double3 a, double3 b) => new double3(a.x * b.x, a.y * b.y, a.z * b.z);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static double3 operator *(double3 a, double b) => new double3(a.x * b, a.y * b, a.z * b);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static double3 operator *(double a, double3 b) => new double3(a * b.x, a * b.y, a * b.z);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static double3 operator /(double3 a, double3 b) => new double3(a.x / b.x, a.y / b.y, a.z / b.z);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static double3 operator /(double3 a, double b) => new double3(a.x / b, a.y / b, a.z / b);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static double3 operator -(double3 a) => new double3(-a.x, -a.y, -a.z);
        public static bool3 operator ==(double3 a, double3 b) => new bool3(a.x == b.x, a.y == b.y, a.z == b.z);
        public static bool3 operator !=(double3 a, double3 b) => new bool3(a.x != b.x, a.y != b.y, a.z != b.z);
        public bool Equals(double3 rhs) => x == rhs.x && y == rhs.y && z == rhs.z;
        public override bool Equals(object o) => o is double3 other && Equals(other);
        public override int GetHashCode() => HashCode.Combine(x, y, z);
        public override string ToString() => $"double3({x}, {y}, {z})";
        public string ToString(string format, IFormatProvider formatProvider) =>
            $"double3({x.ToString(format, formatProvider)}, {y.ToString(format, formatProvider)}, {z.ToString(format, formatProvider)})";
    }

    public partial struct float3
    {
        /// <summary>Rounds each component to the nearest float (Unity.Mathematics: explicit operator float3(double3)).</summary>
        public static explicit operator float3(double3 v) => new float3((float)v.x, (float)v.y, (float)v.z);
    }

    public static partial class math
    {
        public static double3 double3(double x, double y, double z) => new double3(x, y, z);
        public static double3 double3(float3 v) => new double3(v);
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static double3 round(double3 x) => new double3(Math.Round(x.x), Math.Round(x.y), Math.Round(x.z));
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static double3 min(double3 x, double3 y) => new double3(Math.Min(x.x, y.x), Math.Min(x.y, y.y), Math.Min(x.z, y.z));
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static double3 max(double3 x, double3 y) => new double3(Math.Max(x.x, y.x), Math.Max(x.y, y.y), Math.Max(x.z, y.z));
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static double dot(double3 x, double3 y) => x.x * y.x + x.y * y.y + x.z * y.z;
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static double length(double3 x) => Math.Sqrt(dot(x, x));
        [MethodImpl(MethodImplOptions.AggressiveInlining)] public static double distance(double3 x, double3 y) => length(y - x);
    }
}
