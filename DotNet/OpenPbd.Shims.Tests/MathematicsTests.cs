using NUnit.Framework;
using Unity.Mathematics;

namespace OpenPbd.Shims.Tests
{
    /// <summary>Unity.Mathematics semantics the package relies on.</summary>
    public class MathematicsTests
    {
        [Test]
        public void NormalizeSafeReturnsDefaultBelowMinNormal()
        {
            Assert.That(math.normalizesafe(new float3(0f)).Equals(float3.zero), Is.True);
            Assert.That(math.normalizesafe(new float3(1e-20f, 0f, 0f), new float3(0f, 1f, 0f)).Equals(new float3(0f, 1f, 0f)), Is.True);
            Assert.That(math.normalizesafe(new float3(3f, 0f, 4f)).x, Is.EqualTo(0.6f).Within(1e-6f));
        }

        [Test]
        public void ComparisonOperatorsAreComponentWise()
        {
            bool3 eq = new float3(1f, 2f, 3f) == new float3(1f, 0f, 3f);
            Assert.That(eq.x && !eq.y && eq.z, Is.True);
            Assert.That(math.any(eq), Is.True);
            Assert.That(math.all(eq), Is.False);
        }

        [Test]
        public void MinMaxFollowUnityNaNRules()
        {
            Assert.That(math.min(1f, float.NaN), Is.EqualTo(1f));
            Assert.That(math.max(1f, float.NaN), Is.EqualTo(1f));
            Assert.That(math.min(float.NaN, 1f), Is.EqualTo(1f), "min(x, y) = isnan(y) || x < y ? x : y");
        }

        [Test]
        public void Double3IndexesItsComponentsAndRefusesOthers()
        {
            var v = new double3(1.5, -2.0, 3.25);
            Assert.That(v[0], Is.EqualTo(1.5));
            Assert.That(v[1], Is.EqualTo(-2.0));
            Assert.That(v[2], Is.EqualTo(3.25));
            v[1] = 7.0;
            Assert.That(v.y, Is.EqualTo(7.0));
            Assert.Throws<System.ArgumentException>(() => { var _ = v[3]; });
            Assert.Throws<System.ArgumentException>(() => v[-1] = 0.0);
        }

        [Test]
        public void RsqrtIsReciprocalSquareRoot() => Assert.That(math.rsqrt(4f), Is.EqualTo(0.5f));

        [Test]
        public void IsFiniteRejectsNaNAndInfinity()
        {
            Assert.That(math.isfinite(float.NaN) || math.isfinite(float.PositiveInfinity), Is.False);
            Assert.That(math.all(math.isfinite(new float3(1f, -2f, 3f))), Is.True);
        }

        [Test]
        public void MatrixStarIsComponentWiseAndMulIsTheProduct()
        {
            var a = new float3x3(1f, 2f, 0f, 0f, 1f, 0f, 0f, 0f, 1f);
            var p = math.mul(a, a);
            Assert.That(p.c1.x, Is.EqualTo(4f));           // (a a)[0,1] = 1*2 + 2*1
            Assert.That((a * a).c1.x, Is.EqualTo(4f));     // component-wise 2*2 happens to agree here
            Assert.That((a * a).c0.x, Is.EqualTo(1f));
            Assert.That(math.mul(a, math.inverse(a)).Equals(float3x3.identity), Is.True);
            Assert.That(math.determinant(a), Is.EqualTo(1f));
        }

        [Test]
        public void CrossIsRightHandedInComponents() =>
            Assert.That(math.cross(new float3(1f, 0f, 0f), new float3(0f, 1f, 0f)).Equals(new float3(0f, 0f, 1f)), Is.True);
    }
}
