using OpenPbd.Constraints;
using OpenPbd.Dynamics;
using Unity.Burst;
using Unity.Collections;
using Unity.Jobs;
using Unity.Mathematics;

namespace OpenPbd.Solver
{
    /// <summary>Verlet prediction of every free particle (forwards to <see cref="VerletIntegration.Predict"/>).</summary>
    [BurstCompile(FloatMode = FloatMode.Deterministic)]
    public struct IntegrateJob : IJobParallelFor
    {
        public NativeArray<float3> Positions;
        public NativeArray<float3> PreviousPositions;
        [ReadOnly] public NativeArray<float3> Forces;
        [ReadOnly] public NativeArray<float> InverseMasses;
        public SubstepContext Context;
        public float Drag;
        public float MaxSpeed;

        public void Execute(int i)
        {
            float w = InverseMasses[i];
            float3 x = Positions[i], xPrev = PreviousPositions[i];
            if (w == 0f)
            {
                PreviousPositions[i] = x; // pinned: its pin sets the position; keep velocity (x - x_prev) / h right
                return;
            }
            VerletIntegration.Predict(ref x, ref xPrev, Context.Gravity + Forces[i] * w, Context.H, Context.HPrevious, Drag, MaxSpeed);
            Positions[i] = x;
            PreviousPositions[i] = xPrev;
        }
    }

    /// <summary>
    /// Projects sticks [Start, End): as an IJob, one Gauss-Seidel sweep in slot order on one thread; as an
    /// IJobParallelFor over End - Start indices, one colour batch whose sticks share no particle.
    /// </summary>
    [BurstCompile(FloatMode = FloatMode.Deterministic)]
    public struct ProjectSticksJob : IJob, IJobParallelFor
    {
        [NativeDisableParallelForRestriction] public NativeArray<float3> Positions;
        [ReadOnly] public NativeArray<float3> PreviousPositions;
        [ReadOnly] public NativeArray<float> InverseMasses;
        [ReadOnly] public NativeArray<Stick> Sticks;
        [NativeDisableParallelForRestriction] public NativeArray<float> Lambdas;
        public SubstepContext Context;
        public int Start;
        public int End;

        public void Execute()
        {
            for (int slot = Start; slot < End; slot++)
                StickProjection.Project(slot, Positions, PreviousPositions, InverseMasses, Sticks, Lambdas, Context);
        }

        public void Execute(int i) =>
            StickProjection.Project(Start + i, Positions, PreviousPositions, InverseMasses, Sticks, Lambdas, Context);
    }

    /// <summary>Holds every pinned particle at its anchor (forwards to <see cref="PinConstraint.Project"/>).</summary>
    [BurstCompile(FloatMode = FloatMode.Deterministic)]
    public struct ProjectPinsJob : IJob
    {
        public NativeArray<float3> Positions;
        [ReadOnly] public NativeArray<Pin> Pins;

        public void Execute()
        {
            for (int i = 0; i < Pins.Length; i++)
            {
                Pin pin = Pins[i];
                float3 x = Positions[pin.Particle];
                PinConstraint.Project(ref x, pin.Anchor);
                Positions[pin.Particle] = x;
            }
        }
    }

    /// <summary>Clears the XPBD multipliers at the start of a substep.</summary>
    [BurstCompile]
    public struct ClearLambdasJob : IJob
    {
        public NativeArray<float> Lambdas;

        public void Execute()
        {
            for (int i = 0; i < Lambdas.Length; i++) Lambdas[i] = 0f;
        }
    }
}
