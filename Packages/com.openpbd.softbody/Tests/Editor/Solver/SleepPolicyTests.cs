using NUnit.Framework;
using OpenPbd.Solver;
using Unity.Collections;
using Unity.Mathematics;

namespace OpenPbd.Editor.Tests.Solver
{
    /// <summary>The sleep policy's pure functions: the timer, the decision, waking, and the bounds tests between bodies.</summary>
    public class SleepPolicyTests
    {
        static SleepSettings Half => new SleepSettings { Enabled = true, SpeedThreshold = 0.1f, TimeToSleep = 0.5f, ContactMargin = 0.05f, BreakDistance = 1f };

        [Test]
        public void ABodySleepsOnceSlowerThanTheThresholdForTheSetTime()
        {
            var state = new SleepState();
            for (int i = 0; i < 24; i++)
            {
                state = SleepPolicy.AfterStep(state, Half, 0.09f, 0.02f);
                Assert.That(state.Asleep, Is.False, $"step {i}: {state.StillTime} s still");
            }
            state = SleepPolicy.AfterStep(state, Half, 0.09f, 0.02f);
            Assert.That(state.StillTime, Is.EqualTo(0.5f).Within(1e-5f));
            Assert.That(state.Asleep, Is.True, "after 25 steps of 20 ms");
        }

        [Test]
        public void OneFastStepRestartsTheTimer()
        {
            var state = new SleepState();
            for (int i = 0; i < 20; i++) state = SleepPolicy.AfterStep(state, Half, 0.05f, 0.02f);
            state = SleepPolicy.AfterStep(state, Half, 0.1f, 0.02f); // at the threshold is not below it
            Assert.That(state.StillTime, Is.EqualTo(0f));
            Assert.That(state.Asleep, Is.False);
            state = SleepPolicy.AfterStep(state, Half, float.PositiveInfinity, 0.02f);
            Assert.That(state.StillTime, Is.EqualTo(0f), "a non-finite speed never counts as still");
        }

        [Test]
        public void WithSleepingDisabledABodyNeverSleepsAndASleepingOneWakes()
        {
            var off = Half;
            off.Enabled = false;
            var state = new SleepState();
            for (int i = 0; i < 100; i++) state = SleepPolicy.AfterStep(state, off, 0f, 0.02f);
            Assert.That(state.Asleep, Is.False);
            Assert.That(state.StillTime, Is.EqualTo(0f));
            state = SleepPolicy.AfterStep(new SleepState { Asleep = true }, off, 0f, 0.02f);
            Assert.That(state.Asleep, Is.False);
            Assert.That(state.LastWake, Is.EqualTo(WakeReason.Settings));
        }

        [Test]
        public void WakingRecordsTheReasonOnlyForASleepingBody()
        {
            var awake = SleepPolicy.Wake(new SleepState { StillTime = 0.3f }, WakeReason.Force);
            Assert.That(awake.StillTime, Is.EqualTo(0f), "an awake body's timer restarts");
            Assert.That(awake.LastWake, Is.EqualTo(WakeReason.None), "it did not wake: it was awake");
            var woken = SleepPolicy.Wake(new SleepState { Asleep = true, StillTime = 0.6f }, WakeReason.Gravity);
            Assert.That(woken.Asleep, Is.False);
            Assert.That(woken.StillTime, Is.EqualTo(0f));
            Assert.That(woken.LastWake, Is.EqualTo(WakeReason.Gravity));
        }

        [Test]
        public void MaxSpeedIsTheFastestParticleAndNaNIsInfinite()
        {
            var v = new NativeArray<float3>(new[] { new float3(0f, 0.1f, 0f), new float3(3f, 4f, 0f), new float3(-1f, 0f, 0f) }, Allocator.Persistent);
            try
            {
                Assert.That(SleepPolicy.MaxSpeed(v.AsReadOnly()), Is.EqualTo(5f).Within(1e-6f));
                v[2] = new float3(float.NaN, 0f, 0f);
                Assert.That(SleepPolicy.MaxSpeed(v.AsReadOnly()), Is.EqualTo(float.PositiveInfinity));
            }
            finally { v.Dispose(); }
        }

        [Test]
        public void BoundsAreTheParticlesGrownByTheirRadiiInWorldCoordinates()
        {
            using var p = new NativeArray<float3>(new[] { new float3(0f, 0f, 0f), new float3(1f, 2f, -1f) }, Allocator.Persistent);
            using var r = new NativeArray<float>(new[] { 0.1f, 0f }, Allocator.Persistent);
            var b = SleepPolicy.Bounds(p.AsReadOnly(), r.AsReadOnly(), 0.05f, new double3(10000.0, 0.0, 0.0));
            Assert.That(b.Min.x, Is.EqualTo(10000.0 - 0.1).Within(1e-6));
            Assert.That(b.Max.x, Is.EqualTo(10001.05).Within(1e-6), "the default radius where a particle's is smaller");
            Assert.That(b.Max.y, Is.EqualTo(2.05).Within(1e-6));
            Assert.That(b.Min.z, Is.EqualTo(-1.05).Within(1e-6));
        }

        [Test]
        public void GrowGivesMathMinAndMaxBitForBit()
        {
            float[] values = { 0f, -0f, 1f, -1f, 1e-38f, -1e30f, float.MaxValue, float.PositiveInfinity, float.NegativeInfinity, float.NaN, 0.5f, -0.5f };
            var random = new System.Random(3);
            float Pick() => values[random.Next(values.Length)];
            for (int n = 0; n < 5000; n++)
            {
                float3 lo = float.PositiveInfinity, hi = float.NegativeInfinity, mathLo = lo, mathHi = hi;
                for (int k = 0; k < 4; k++) // from the infinite start, as Bounds grows it
                {
                    float3 a = new float3(Pick(), Pick(), Pick()), b = new float3(Pick(), Pick(), Pick());
                    SleepPolicy.Grow(ref lo, ref hi, a, b);
                    mathLo = math.min(mathLo, a);
                    mathHi = math.max(mathHi, b);
                    BitAssert.SameBits(mathLo, lo, "lo");
                    BitAssert.SameBits(mathHi, hi, "hi");
                }
            }
        }

        [Test]
        public void NearIsWithinTheMarginAndTheEmptyBoxIsNearNothing()
        {
            var a = new WorldBounds { Min = new double3(0, 0, 0), Max = new double3(1, 1, 1) };
            var b = new WorldBounds { Min = new double3(1.04, 0, 0), Max = new double3(2, 1, 1) };
            Assert.That(SleepPolicy.Near(a, b, 0.05), Is.True);
            Assert.That(SleepPolicy.Near(a, b, 0.03), Is.False);
            Assert.That(SleepPolicy.Near(b, a, 0.03), Is.False, "symmetric");
            Assert.That(SleepPolicy.Near(a, WorldBounds.Empty, 1e9), Is.False);
            Assert.That(SleepPolicy.Near(a, new double3(1.6, 1.8, 0.5), 1.0001), Is.True, "0.6, 0.8 away: 1 m");
            Assert.That(SleepPolicy.Near(a, new double3(1.6, 1.81, 0.5), 1.0001), Is.False, "1.008 m away");
            Assert.That(SleepPolicy.Near(a, new double3(0.5, 0.5, 0.5), 0.0), Is.True, "inside");
        }
    }
}
