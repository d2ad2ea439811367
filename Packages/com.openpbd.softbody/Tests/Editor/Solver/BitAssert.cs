using NUnit.Framework;
using Unity.Mathematics;

namespace OpenPbd.Editor.Tests.Solver
{
    /// <summary>Bit-for-bit equality of floats (NaN payloads and signed zeros included), for the determinism tests.</summary>
    static class BitAssert
    {
        public static void SameBits(float expected, float actual, string what) =>
            Assert.That(math.asint(actual), Is.EqualTo(math.asint(expected)), $"{what}: {expected:R} expected, got {actual:R}");

        public static void SameBits(double expected, double actual, string what) =>
            Assert.That(System.BitConverter.DoubleToInt64Bits(actual), Is.EqualTo(System.BitConverter.DoubleToInt64Bits(expected)), $"{what}: {expected:R} expected, got {actual:R}");

        public static void SameBits(double3 expected, double3 actual, string what)
        {
            SameBits(expected.x, actual.x, what + ".x");
            SameBits(expected.y, actual.y, what + ".y");
            SameBits(expected.z, actual.z, what + ".z");
        }

        public static void SameBits(float3 expected, float3 actual, string what)
        {
            SameBits(expected.x, actual.x, what + ".x");
            SameBits(expected.y, actual.y, what + ".y");
            SameBits(expected.z, actual.z, what + ".z");
        }
    }
}
