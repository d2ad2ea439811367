using System;

namespace Unity.Mathematics
{
    /// <summary>Shim of Unity.Mathematics.bool3.</summary>
    [Serializable]
    public partial struct bool3 : IEquatable<bool3>
    {
        public bool x, y, z;
        public bool3(bool x, bool y, bool z) { this.x = x; this.y = y; this.z = z; }
        public bool3(bool v) { this.x = v; this.y = v; this.z = v; }
        public static implicit operator bool3(bool v) => new bool3(v);
        public static bool3 operator &(bool3 a, bool3 b) => new bool3(a.x & b.x, a.y & b.y, a.z & b.z);
        public static bool3 operator |(bool3 a, bool3 b) => new bool3(a.x | b.x, a.y | b.y, a.z | b.z);
        public static bool3 operator ^(bool3 a, bool3 b) => new bool3(a.x ^ b.x, a.y ^ b.y, a.z ^ b.z);
        public static bool3 operator ==(bool3 a, bool3 b) => new bool3(a.x == b.x, a.y == b.y, a.z == b.z);
        public static bool3 operator !=(bool3 a, bool3 b) => new bool3(a.x != b.x, a.y != b.y, a.z != b.z);
        public static bool3 operator !(bool3 a) => new bool3(!a.x, !a.y, !a.z);
        public bool Equals(bool3 rhs) => x == rhs.x && y == rhs.y && z == rhs.z;
        public override bool Equals(object o) => o is bool3 converted && Equals(converted);
        public override int GetHashCode() => (x ? 1 : 0) ^ (y ? 2 : 0) ^ (z ? 4 : 0);
        public override string ToString() => string.Format("bool3({0}, {1}, {2})", x, y, z);
    }

    public static partial class math
    {
        public static bool any(bool3 x) => x.x || x.y || x.z;
        public static bool all(bool3 x) => x.x && x.y && x.z;
        public static bool3 bool3(bool x, bool y, bool z) => new bool3(x, y, z);
    }
}
