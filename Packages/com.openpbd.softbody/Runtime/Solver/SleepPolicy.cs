using System;
using System.Runtime.CompilerServices;
using Unity.Collections;
using Unity.Mathematics;

namespace OpenPbd.Solver
{
    /// <summary>When a body may sleep: all its particles slower than <see cref="SpeedThreshold"/> for <see cref="TimeToSleep"/>.</summary>
    [Serializable]
    public struct SleepSettings
    {
        /// <summary>Whether the body may sleep at all.</summary>
        public bool Enabled;

        /// <summary>A body sleeps only while every particle is slower than this (m/s).</summary>
        public float SpeedThreshold;

        /// <summary>How long every particle must have stayed below the threshold (s).</summary>
        public float TimeToSleep;

        /// <summary>An awake body whose bounds come this close (m) to a sleeping body's bounds wakes it (a possible contact).</summary>
        public float ContactMargin;

        /// <summary>A stick breaking within this distance (m) of a sleeping body's bounds wakes it.</summary>
        public float BreakDistance;

        /// <summary>Enabled; 0.03 m/s for 0.5 s (Jolt's defaults for rigid bodies); 5 cm contact margin; 1 m break distance.</summary>
        public static SleepSettings Default => new SleepSettings
        {
            Enabled = true,
            SpeedThreshold = 0.03f,
            TimeToSleep = 0.5f,
            ContactMargin = 0.05f,
            BreakDistance = 1f,
        };
    }

    /// <summary>What woke a sleeping body (or None while it has not slept).</summary>
    public enum WakeReason
    {
        None = 0,
        /// <summary>A collider in range appeared, left, moved or belongs to a moving Rigidbody; or an awake body came near.</summary>
        Contact = 1,
        /// <summary>A force or an impulse was applied.</summary>
        Force = 2,
        /// <summary>A pin or soft pin was added, removed or its anchor moved.</summary>
        Pin = 3,
        /// <summary>Its settings changed (stiffness, gravity scale, mass, sleeping turned off, ...).</summary>
        Settings = 4,
        /// <summary>Physics.gravity changed.</summary>
        Gravity = 5,
        /// <summary>Its transform was moved, turned or scaled.</summary>
        Transform = 6,
        /// <summary>A stick broke nearby.</summary>
        StickBroken = 7,
        /// <summary>Woken by a call (WakeUp).</summary>
        Requested = 8,
    }

    /// <summary>A body's sleep state: plain data the policy advances.</summary>
    public struct SleepState
    {
        /// <summary>Whether the body sleeps: it is not stepped, and its state stays as it was, bit for bit.</summary>
        public bool Asleep;

        /// <summary>How long (s) every particle has been slower than the threshold.</summary>
        public float StillTime;

        /// <summary>What woke it last.</summary>
        public WakeReason LastWake;
    }

    /// <summary>An axis-aligned box in world coordinates (double, for bodies far from the origin).</summary>
    public struct WorldBounds
    {
        public double3 Min, Max;

        /// <summary>The empty box (contains nothing, overlaps nothing).</summary>
        public static WorldBounds Empty => new WorldBounds { Min = double.PositiveInfinity, Max = double.NegativeInfinity };

        /// <summary>The box [lo, hi] of a frame at <paramref name="origin"/> in world coordinates (infinite corners stay infinite: the empty box stays empty).</summary>
        public static WorldBounds FromLocal(float3 lo, float3 hi, double3 origin) => new WorldBounds { Min = origin + (double3)lo, Max = origin + (double3)hi };

        public bool IsEmpty => Min.x > Max.x || Min.y > Max.y || Min.z > Max.z;

        /// <summary>The box moved by <paramref name="shift"/> (m), as a floating origin moves the world (the empty box stays empty).</summary>
        public WorldBounds Moved(double3 shift) => new WorldBounds { Min = Min + shift, Max = Max + shift };
    }

    /// <summary>
    /// The sleep policy as small pure functions over plain data: the body layer measures, calls them, and reacts.
    /// A body falls asleep after every particle stayed slower than <see cref="SleepSettings.SpeedThreshold"/> for
    /// <see cref="SleepSettings.TimeToSleep"/> of simulated time; any wake trigger resets the timer.
    /// </summary>
    public static class SleepPolicy
    {
        /// <summary>The largest particle speed (m/s); 0 for no particles, +infinity if a velocity is not finite.</summary>
        public static float MaxSpeed(NativeArray<float3>.ReadOnly velocities)
        {
            float max = 0f;
            for (int i = 0; i < velocities.Length; i++)
            {
                float s = math.lengthsq(velocities[i]);
                if (!(s <= max)) max = float.IsNaN(s) ? float.PositiveInfinity : s;
            }
            return math.sqrt(max);
        }

        /// <summary>
        /// The state after a step of <paramref name="dt"/> seconds whose fastest particle moved at <paramref name="maxSpeed"/>:
        /// the timer grows while the body is slower than the threshold and resets otherwise; the body falls asleep when the
        /// timer reaches <see cref="SleepSettings.TimeToSleep"/>. With sleeping disabled it stays awake with the timer at 0.
        /// </summary>
        public static SleepState AfterStep(SleepState state, in SleepSettings settings, float maxSpeed, float dt)
        {
            if (!settings.Enabled) return state.Asleep ? Wake(state, WakeReason.Settings) : new SleepState { LastWake = state.LastWake };
            if (state.Asleep) return state;
            state.StillTime = maxSpeed < settings.SpeedThreshold ? state.StillTime + dt : 0f;
            state.Asleep = state.StillTime >= settings.TimeToSleep;
            return state;
        }

        /// <summary>Awake, the timer at 0, woken by <paramref name="reason"/> (an awake body keeps its last reason unless the timer ran).</summary>
        public static SleepState Wake(SleepState state, WakeReason reason)
        {
            if (state.Asleep) state.LastWake = reason;
            state.Asleep = false;
            state.StillTime = 0f;
            return state;
        }

        /// <summary>The world bounds of particles at <paramref name="positions"/> (relative to <paramref name="origin"/>) grown by their radii.</summary>
        public static WorldBounds Bounds(NativeArray<float3>.ReadOnly positions, NativeArray<float>.ReadOnly radii, float defaultRadius, double3 origin)
        {
            LocalBounds(positions, radii, defaultRadius, out float3 lo, out float3 hi);
            return WorldBounds.FromLocal(lo, hi, origin);
        }

        /// <summary>The bounds [lo, hi] of particles at <paramref name="positions"/> grown by their radii, in their own frame (lo = +infinity, hi = -infinity for none).</summary>
        public static void LocalBounds(NativeArray<float3>.ReadOnly positions, NativeArray<float>.ReadOnly radii, float defaultRadius, out float3 lo, out float3 hi)
        {
            float3 l = float.PositiveInfinity, h = float.NegativeInfinity; // locals, so the loop keeps them in registers
            for (int i = 0; i < positions.Length; i++)
            {
                float r = math.max(radii[i], defaultRadius);
                float3 p = positions[i];
                Grow(ref l, ref h, p - r, p + r);
            }
            lo = l;
            hi = h;
        }

        /// <summary>
        /// lo = math.min(lo, a) and hi = math.max(hi, b), component by component, with the same results for lo and hi that
        /// are not NaN (they start infinite): a NaN in a or b is skipped, and on a tie the new value is kept, as math.min and
        /// math.max keep it. Written as compare-and-assign, which
        /// the main thread's JIT (Mono in Unity, RyuJIT in the harness) runs about twice as fast as math.min's NaN test.
        /// </summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static void Grow(ref float3 lo, ref float3 hi, float3 a, float3 b)
        {
            if (a.x <= lo.x) lo.x = a.x;
            if (a.y <= lo.y) lo.y = a.y;
            if (a.z <= lo.z) lo.z = a.z;
            if (b.x >= hi.x) hi.x = b.x;
            if (b.y >= hi.y) hi.y = b.y;
            if (b.z >= hi.z) hi.z = b.z;
        }

        /// <summary>Whether two boxes come within <paramref name="margin"/> (m) of each other.</summary>
        public static bool Near(in WorldBounds a, in WorldBounds b, double margin)
        {
            if (a.IsEmpty || b.IsEmpty) return false;
            return a.Min.x - margin <= b.Max.x && a.Min.y - margin <= b.Max.y && a.Min.z - margin <= b.Max.z &&
                   b.Min.x - margin <= a.Max.x && b.Min.y - margin <= a.Max.y && b.Min.z - margin <= a.Max.z;
        }

        /// <summary>Whether <paramref name="point"/> lies within <paramref name="distance"/> (m) of the box.</summary>
        public static bool Near(in WorldBounds a, double3 point, double distance)
        {
            if (a.IsEmpty) return false;
            double dx = Math.Max(Math.Max(a.Min.x - point.x, point.x - a.Max.x), 0.0);
            double dy = Math.Max(Math.Max(a.Min.y - point.y, point.y - a.Max.y), 0.0);
            double dz = Math.Max(Math.Max(a.Min.z - point.z, point.z - a.Max.z), 0.0);
            return dx * dx + dy * dy + dz * dz <= distance * distance;
        }
    }
}
