using System;

namespace Unity.Mathematics
{
    /// <summary>Shim of Unity.Mathematics.bool2.</summary>
    [Serializable]
    public partial struct bool2 : IEquatable<bool2>
    {
        public bool x, y;
        public bool2(bool x, bool y) { this.x = x; this.y = y; }
        public bool2(bool v) { this.x = v; this.y = v; }
        public static implicit operator bool2(bool v) => new bool2(v);
        public static bool2 operator &(bool2 a, bool2 b) => new bool2(a.x & b.x, a.y & b.y);
        public static bool2 operator |(bool2 a, bool2 b) => new bool2(a.x | b.x, a.y | b.y);
        public static bool2 operator ^(bool2 a, bool2 b) => new bool2(a.x ^ b.x, a.y ^ b.y);
        public static bool2 operator ==(bool2 a, bool2 b) => new bool2(a.x == b.x, a.y == b.y);
        public static bool2 operator !=(bool2 a, bool2 b) => new bool2(a.x != b.x, a.y != b.y);
        public static bool2 operator !(bool2 a) => new bool2(!a.x, !a.y);
        public bool Equals(bool2 rhs) => x == rhs.x && y == rhs.y;
        public override bool Equals(object o) => o is bool2 converted && Equals(converted);
        public override int GetHashCode() => (x ? 1 : 0) ^ (y ? 2 : 0);
        public override string ToString() => string.Format("bool2({0}, {1})", x, y);
    }

    public static partial class math
    {
        public static bool any(bool2 x) => x.x || x.y;
        public static bool all(bool2 x) => x.x && x.y;
        public static bool2 bool2(bool x, bool y) => new bool2(x, y);
    }
}
