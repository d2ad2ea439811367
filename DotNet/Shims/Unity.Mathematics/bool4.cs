using System;

namespace Unity.Mathematics
{
    /// <summary>Shim of Unity.Mathematics.bool4.</summary>
    [Serializable]
    public partial struct bool4 : IEquatable<bool4>
    {
        public bool x, y, z, w;
        public bool4(bool x, bool y, bool z, bool w) { this.x = x; this.y = y; this.z = z; this.w = w; }
        public bool4(bool v) { this.x = v; this.y = v; this.z = v; this.w = v; }
        public static implicit operator bool4(bool v) => new bool4(v);
        public static bool4 operator &(bool4 a, bool4 b) => new bool4(a.x & b.x, a.y & b.y, a.z & b.z, a.w & b.w);
        public static bool4 operator |(bool4 a, bool4 b) => new bool4(a.x | b.x, a.y | b.y, a.z | b.z, a.w | b.w);
        public static bool4 operator ^(bool4 a, bool4 b) => new bool4(a.x ^ b.x, a.y ^ b.y, a.z ^ b.z, a.w ^ b.w);
        public static bool4 operator ==(bool4 a, bool4 b) => new bool4(a.x == b.x, a.y == b.y, a.z == b.z, a.w == b.w);
        public static bool4 operator !=(bool4 a, bool4 b) => new bool4(a.x != b.x, a.y != b.y, a.z != b.z, a.w != b.w);
        public static bool4 operator !(bool4 a) => new bool4(!a.x, !a.y, !a.z, !a.w);
        public bool Equals(bool4 rhs) => x == rhs.x && y == rhs.y && z == rhs.z && w == rhs.w;
        public override bool Equals(object o) => o is bool4 converted && Equals(converted);
        public override int GetHashCode() => (x ? 1 : 0) ^ (y ? 2 : 0) ^ (z ? 4 : 0) ^ (w ? 8 : 0);
        public override string ToString() => string.Format("bool4({0}, {1}, {2}, {3})", x, y, z, w);
    }

    public static partial class math
    {
        public static bool any(bool4 x) => x.x || x.y || x.z || x.w;
        public static bool all(bool4 x) => x.x && x.y && x.z && x.w;
        public static bool4 bool4(bool x, bool y, bool z, bool w) => new bool4(x, y, z, w);
    }
}
