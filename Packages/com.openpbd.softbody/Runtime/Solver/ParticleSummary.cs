using Unity.Collections;
using Unity.Mathematics;

namespace OpenPbd.Solver
{
    /// <summary>
    /// What the main thread asks of a body's particles after a step: their bounds in the system's frame, each particle
    /// grown by its radius (at least a default), and the largest particle speed. <see cref="SoftbodySimulation"/> computes
    /// it at the end of the step's jobs (<see cref="SummarizeParticlesJob"/>), on the thread that just wrote the particles
    /// and in Burst under Unity, instead of two loops per body and step on the main thread (Mono under Unity).
    /// </summary>
    public struct ParticleSummary
    {
        /// <summary>The low and high corners (m, the system's frame); +infinity and -infinity with no particle.</summary>
        public float3 Min, Max;

        /// <summary>The largest particle speed (m/s): 0 with no particle, +infinity if a velocity is not finite.</summary>
        public float MaxSpeed;

        /// <summary>The summary of particles at <paramref name="positions"/> moving at <paramref name="velocities"/>, radius at least <paramref name="defaultRadius"/>.</summary>
        public static ParticleSummary Of(NativeArray<float3>.ReadOnly positions, NativeArray<float3>.ReadOnly velocities,
            NativeArray<float>.ReadOnly radii, float defaultRadius)
        {
            SleepPolicy.LocalBounds(positions, radii, defaultRadius, out float3 lo, out float3 hi);
            return new ParticleSummary { Min = lo, Max = hi, MaxSpeed = SleepPolicy.MaxSpeed(velocities) };
        }

        /// <summary>The bounds in world coordinates for a system whose frame is at <paramref name="origin"/> (as <see cref="SleepPolicy.Bounds"/> gives them).</summary>
        public WorldBounds World(double3 origin) => WorldBounds.FromLocal(Min, Max, origin);
    }
}
