using System;
using NUnit.Framework;
using OpenPbd.Skinning;
using Unity.Mathematics;

namespace OpenPbd.Editor.Tests.Skinning
{
    /// <summary>
    /// The rotation extraction of Müller et al. 2016 against its claims: R of A = R S exactly, convergence from any start,
    /// proper rotations for inverted A, and no NaN for degenerate input.
    /// </summary>
    public class RotationExtractionTests
    {
        [Test]
        public void RotationOfStretchedRotationIsExact([Values(1, 2, 3)] int seed)
        {
            var random = new Random(seed);
            float worst = 0f;
            for (int trial = 0; trial < 10000; trial++)
            {
                quaternion r = RandomRotations.Uniform(random);
                float3x3 a = math.mul(new float3x3(r), RandomRotations.SymmetricPositiveDefinite(random, 0.2f, 5f));
                quaternion q = quaternion.identity;
                RotationExtraction.Extract(a, ref q);
                worst = math.max(worst, AngleBetween(q, r));
            }
            Assert.That(worst, Is.LessThan(1e-5f));
        }

        /// <summary>The rotation angle of conj(q1) q2 from its vector part, 2 asin |v| (acos of w resolves only ~5e-4 rad in float32).</summary>
        static float AngleBetween(quaternion q1, quaternion q2)
        {
            float4 d = math.mul(math.conjugate(q1), q2).value;
            return 2f * math.asin(math.min(1f, math.length(d.xyz)));
        }

        [Test]
        public void RandomStartsConvergeToIdentity()
        {
            var random = new Random(3);
            const int starts = 100000;
            var histogram = new int[RotationExtraction.DefaultMaxIterations + 2];
            int notConverged = 0;
            for (int s = 0; s < starts; s++)
            {
                quaternion q = RandomRotations.Uniform(random);
                int iterations = IterationsTo(float3x3.identity, ref q, quaternion.identity, 1e-3f);
                if (iterations < 0) notConverged++;
                else histogram[iterations]++;
            }
            int beyond9 = 0;
            for (int i = 10; i < histogram.Length; i++) beyond9 += histogram[i];
            TestContext.WriteLine($"iterations to 1e-3 rad from 1e5 uniform starts: {string.Join(" ", histogram)}");
            Assert.That(notConverged, Is.EqualTo(0));
            Assert.That(beyond9, Is.EqualTo(0), "every start within 9 iterations");
        }

        [Test]
        public void PaperStepContractsByOneThirdNearTheOptimum()
        {
            // For A = I and R a turn by theta about n: g = -2 sin(theta) n, t = 1 + 2 cos(theta), so one step of Müller et
            // al. leaves theta - 2 sin(theta) / (1 + 2 cos(theta)) ~ theta / 3: linear convergence, the reason for Newton.
            const float theta = 0.01f;
            quaternion q = quaternion.AxisAngle(math.normalize(new float3(1f, 2f, 3f)), theta);
            RotationExtraction.ExtractFixedPoint(float3x3.identity, ref q, 1, 0f);
            Assert.That(AngleBetween(q, quaternion.identity), Is.EqualTo(theta / 3f).Within(0.01f * theta / 3f));
            quaternion newton = quaternion.AxisAngle(math.normalize(new float3(1f, 2f, 3f)), theta);
            RotationExtraction.Extract(float3x3.identity, ref newton, 1, 0f);
            Assert.That(AngleBetween(newton, quaternion.identity), Is.LessThan(1e-5f), "Newton: theta - tan(theta) ~ theta^3 / 3");
        }

        [Test]
        public void PaperIterationConvergesToTheSameRotation()
        {
            var random = new Random(8);
            for (int trial = 0; trial < 1000; trial++)
            {
                quaternion r = RandomRotations.Uniform(random);
                float3x3 a = math.mul(new float3x3(r), RandomRotations.SymmetricPositiveDefinite(random, 0.5f, 2f));
                quaternion q = math.mul(RandomRotations.Within(random, math.radians(90f)), r);
                RotationExtraction.ExtractFixedPoint(a, ref q, 500, 1e-8f);
                Assert.That(AngleBetween(q, r), Is.LessThan(1e-4f));
            }
        }

        [Test]
        public void WarmStartsWithinSixtyDegreesConvergeInAboutThreeIterations()
        {
            var random = new Random(4);
            const int starts = 100000;
            int within3 = 0, worst = 0;
            for (int s = 0; s < starts; s++)
            {
                quaternion r = RandomRotations.Uniform(random);
                float3x3 a = math.mul(new float3x3(r), RandomRotations.SymmetricPositiveDefinite(random, 0.5f, 2f));
                quaternion q = math.mul(RandomRotations.Within(random, math.radians(60f)), r);
                int iterations = IterationsTo(a, ref q, r, 1e-3f);
                Assert.That(iterations, Is.GreaterThanOrEqualTo(0), "converges");
                worst = math.max(worst, iterations);
                if (iterations <= 3) within3++;
            }
            TestContext.WriteLine($"warm starts: {within3} of {starts} within 3 iterations, worst {worst}");
            Assert.That(within3, Is.GreaterThan(starts * 9 / 10));
            Assert.That(worst, Is.LessThanOrEqualTo(9));
        }

        /// <summary>Single steps until q is within tolerance of expected; -1 if the iteration cap is reached first.</summary>
        static int IterationsTo(float3x3 a, ref quaternion q, quaternion expected, float tolerance)
        {
            for (int i = 0; i <= RotationExtraction.DefaultMaxIterations; i++)
            {
                if (AngleBetween(q, expected) <= tolerance) return i;
                RotationExtraction.Extract(a, ref q, 1, 0f);
            }
            return -1;
        }

        [Test]
        public void InvertedDeformationGivesAProperRotation()
        {
            var random = new Random(5);
            for (int trial = 0; trial < 1000; trial++)
            {
                quaternion r = RandomRotations.Uniform(random);
                float3x3 mirror = new float3x3(-1f, 0f, 0f, 0f, 1f, 0f, 0f, 0f, 1f);
                float3x3 a = math.mul(new float3x3(r), math.mul(mirror, RandomRotations.SymmetricPositiveDefinite(random, 0.5f, 2f)));
                Assume.That(math.determinant(a), Is.LessThan(0f));
                quaternion q = quaternion.identity;
                // A flipped stretch close to another one leaves a nearly flat direction (curvature s_2 - s_3): more iterations.
                RotationExtraction.Extract(a, ref q, 200);
                var m = new float3x3(q);
                Assert.That(math.determinant(m), Is.EqualTo(1f).Within(1e-5f));
                Assert.That(math.length(math.mul(math.transpose(m), m).c0 - new float3(1f, 0f, 0f)), Is.LessThan(1e-5f), "orthonormal");
                // The result maximises tr(R^T A) over proper rotations: no small turn increases it.
                float best = Trace(m, a);
                for (int axis = 0; axis < 3; axis++)
                    for (int sign = -1; sign <= 1; sign += 2)
                    {
                        var turned = math.mul(new float3x3(quaternion.AxisAngle(Unit(axis) * sign, 1e-2f)), m);
                        Assert.That(Trace(turned, a), Is.LessThanOrEqualTo(best + 1e-5f * best));
                    }
            }
        }

        static float3 Unit(int axis) => axis == 0 ? new float3(1f, 0f, 0f) : axis == 1 ? new float3(0f, 1f, 0f) : new float3(0f, 0f, 1f);
        static float Trace(float3x3 r, float3x3 a) => math.dot(r.c0, a.c0) + math.dot(r.c1, a.c1) + math.dot(r.c2, a.c2);

        [Test]
        public void ZeroDeformationKeepsThePreviousRotation()
        {
            quaternion previous = quaternion.Euler(new float3(0.3f, -1.2f, 2f));
            quaternion q = previous;
            Assert.That(RotationExtraction.Extract(float3x3.zero, ref q), Is.EqualTo(0));
            Assert.That(q, Is.EqualTo(previous));
        }

        [Test]
        public void RankOneDeformationAlignsTheFirstAxis()
        {
            var random = new Random(6);
            for (int trial = 0; trial < 1000; trial++)
            {
                float3 u = RandomRotations.Axis(random) * 2.5f;
                var a = new float3x3(u, float3.zero, float3.zero); // A = u e_x^T
                quaternion q = RandomRotations.Uniform(random);
                if (math.dot(math.rotate(q, new float3(1f, 0f, 0f)), u) < -0.999f * math.length(u)) continue; // the saddle point
                RotationExtraction.Extract(a, ref q);
                Assert.That(math.dot(math.rotate(q, new float3(1f, 0f, 0f)), math.normalize(u)), Is.GreaterThan(1f - 1e-5f));
            }
        }

        [Test]
        public void RankOneDeformationKeepsTheTwist()
        {
            // A = e_x e_x^T already satisfied by a start turned about x: nothing to change.
            quaternion start = quaternion.RotateX(1.1f);
            quaternion q = start;
            RotationExtraction.Extract(new float3x3(new float3(1f, 0f, 0f), float3.zero, float3.zero), ref q);
            Assert.That(AngleBetween(q, start), Is.LessThan(1e-6f));
        }

        static readonly float[] s_Awkward = { 0f, 1f, -1f, 1e-30f, -1e-30f, 1e30f, -1e30f, float.MaxValue, -float.MaxValue, float.Epsilon, 1e-20f };

        [Test]
        public void NoNaNForDegenerateFiniteInput()
        {
            var random = new Random(7);
            for (int trial = 0; trial < 20000; trial++)
            {
                var a = new float3x3(Pick(random), Pick(random), Pick(random));
                quaternion q = trial % 2 == 0 ? quaternion.identity : RandomRotations.Uniform(random);
                RotationExtraction.Extract(a, ref q);
                Assert.That(math.all(math.isfinite(q.value)), $"A = {a}: q = {q}");
                Assert.That(math.length(q.value), Is.EqualTo(1f).Within(1e-5f), $"A = {a}");
            }
        }

        static float3 Pick(Random random) => new float3(
            s_Awkward[random.Next(s_Awkward.Length)], s_Awkward[random.Next(s_Awkward.Length)], s_Awkward[random.Next(s_Awkward.Length)]);
    }
}
