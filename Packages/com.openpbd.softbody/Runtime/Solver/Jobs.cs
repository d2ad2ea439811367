using System.Runtime.CompilerServices;
using OpenPbd.Constraints;
using OpenPbd.Dynamics;
using Unity.Burst;
using Unity.Collections;
using Unity.Jobs;
using Unity.Mathematics;

namespace OpenPbd.Solver
{
    /// <summary>Verlet prediction of every particle's substep displacement (forwards to <see cref="VerletIntegration.Predict"/>).</summary>
    [BurstCompile(FloatMode = FloatMode.Deterministic)]
    public struct IntegrateJob : IJobParallelFor
    {
        [ReadOnly] public NativeArray<float3> Velocities;
        [ReadOnly] public NativeArray<float3> Forces;
        [ReadOnly] public NativeArray<float> InverseMasses;
        [WriteOnly] public NativeArray<float3> Displacements;
        public SubstepContext Context;
        public float Drag;
        public float MaxSpeed;

        public void Execute(int i)
        {
            float w = InverseMasses[i];
            Displacements[i] = w == 0f
                ? float3.zero // pinned: its pin sets the displacement
                : VerletIntegration.Predict(Velocities[i], Context.Gravity + Forces[i] * w, Context.H, Context.HPrevious, Drag, MaxSpeed);
        }
    }

    /// <summary>Ends a substep for every particle (forwards to <see cref="VerletIntegration.Commit"/>).</summary>
    [BurstCompile(FloatMode = FloatMode.Deterministic)]
    public struct CommitJob : IJobParallelFor
    {
        public NativeArray<float3> Positions;
        public NativeArray<float3> Velocities;
        [ReadOnly] public NativeArray<float3> Displacements;
        public float H;

        public void Execute(int i)
        {
            float3 x = Positions[i], v = Velocities[i];
            VerletIntegration.Commit(ref x, ref v, Displacements[i], H);
            Positions[i] = x;
            Velocities[i] = v;
        }
    }

    /// <summary>
    /// Projects sticks [Start, End): as an IJob, one Gauss-Seidel sweep in slot order on one thread; as an
    /// IJobParallelFor over End - Start indices, one colour batch whose sticks share no particle.
    /// </summary>
    [BurstCompile(FloatMode = FloatMode.Deterministic)]
    public struct ProjectSticksJob : IJob, IJobParallelFor
    {
        [ReadOnly] public NativeArray<float3> Positions;
        [NativeDisableParallelForRestriction] public NativeArray<float3> Displacements;
        [ReadOnly] public NativeArray<float> InverseMasses;
        [ReadOnly] public NativeArray<Stick> Sticks;
        [NativeDisableParallelForRestriction] public NativeArray<float> Lambdas;
        public SubstepContext Context;
        public int Start;
        public int End;

        /// <summary>The job over slots [<paramref name="start"/>, <paramref name="end"/>) of <paramref name="system"/>'s sticks.</summary>
        public static ProjectSticksJob Over(VerletParticleSystem system, in SubstepContext context, int start, int end) => new ProjectSticksJob
        {
            Positions = system.Positions,
            Displacements = system.Displacements,
            InverseMasses = system.InverseMasses,
            Sticks = system.Sticks,
            Lambdas = system.Lambdas,
            Context = context,
            Start = start,
            End = end,
        };

        [MethodImpl(MethodImplOptions.NoInlining)] // one compiled sweep loop, whatever calls it
        public void Execute()
        {
            for (int slot = Start; slot < End; slot++)
            {
                // The other models out of line: the loop then holds only the XPBD kernel's values in registers.
                if (Sticks[slot].Model == StickModel.Xpbd) StickProjection.ProjectXpbd(slot, Positions, Displacements, InverseMasses, Sticks, Lambdas, Context);
                else StickLaneProjection.ProjectScalar(slot, slot + 1, Positions, Displacements, InverseMasses, Sticks, Lambdas, Context);
            }
        }

        public void Execute(int i) =>
            StickProjection.Project(Start + i, Positions, Displacements, InverseMasses, Sticks, Lambdas, Context);
    }

    /// <summary>
    /// One colour batch [Start, End) in lanes of four: an IJobParallelFor over the batch's runs of
    /// <see cref="StickSolver.SticksPerJobIndex"/> sticks; index i projects slots Start + 512 i to Start + 512 i + 511 with
    /// <see cref="StickLaneProjection.ProjectBatch"/> (one compiled group loop per index, not a call per group).
    /// </summary>
    [BurstCompile(FloatMode = FloatMode.Deterministic)]
    public struct ProjectStickLanesJob : IJobParallelFor
    {
        [ReadOnly] public NativeArray<float3> Positions;
        [NativeDisableParallelForRestriction] public NativeArray<float3> Displacements;
        [ReadOnly] public NativeArray<float> InverseMasses;
        [ReadOnly] public NativeArray<Stick> Sticks;
        [NativeDisableParallelForRestriction] public NativeArray<float> Lambdas;
        public SubstepContext Context;
        public int Start;
        public int End;

        /// <summary>The job over colour batch [<paramref name="start"/>, <paramref name="end"/>) of <paramref name="system"/>'s sticks.</summary>
        public static ProjectStickLanesJob Over(VerletParticleSystem system, in SubstepContext context, int start, int end) => new ProjectStickLanesJob
        {
            Positions = system.Positions,
            Displacements = system.Displacements,
            InverseMasses = system.InverseMasses,
            Sticks = system.Sticks,
            Lambdas = system.Lambdas,
            Context = context,
            Start = start,
            End = end,
        };

        /// <summary>Job indices for [start, end): runs of <see cref="StickSolver.SticksPerJobIndex"/> sticks, the last one shorter.</summary>
        public static int Indices(int start, int end) => (end - start + StickSolver.SticksPerJobIndex - 1) / StickSolver.SticksPerJobIndex;

        public void Execute(int index)
        {
            int first = Start + index * StickSolver.SticksPerJobIndex;
            StickLaneProjection.ProjectBatch(first, math.min(End, first + StickSolver.SticksPerJobIndex), Positions, Displacements, InverseMasses, Sticks, Lambdas, Context);
        }
    }

    /// <summary>The particles' <see cref="ParticleSummary"/> at the end of a step into Summary[0] (forwards to <see cref="ParticleSummary.Of"/>).</summary>
    [BurstCompile(FloatMode = FloatMode.Deterministic)]
    public struct SummarizeParticlesJob : IJob
    {
        [ReadOnly] public NativeArray<float3> Positions;
        [ReadOnly] public NativeArray<float3> Velocities;
        [ReadOnly] public NativeArray<float> Radii;
        public float DefaultRadius;
        [WriteOnly] public NativeArray<ParticleSummary> Summary;

        public void Execute() => Summary[0] = ParticleSummary.Of(Positions.AsReadOnly(), Velocities.AsReadOnly(), Radii.AsReadOnly(), DefaultRadius);
    }

    /// <summary>
    /// Every colour batch in turn on one thread, each in lanes of four (<see cref="StickLaneProjection.ProjectBatch"/>), and
    /// the colouring's sequential overflow batch last, stick by stick: one job per sweep instead of one per batch, for
    /// systems too small to share (see <see cref="StickSolver.OneJobBelowSticks"/>).
    /// </summary>
    [BurstCompile(FloatMode = FloatMode.Deterministic)]
    public struct ProjectStickBatchesJob : IJob
    {
        [ReadOnly] public NativeArray<float3> Positions;
        public NativeArray<float3> Displacements;
        [ReadOnly] public NativeArray<float> InverseMasses;
        [ReadOnly] public NativeArray<Stick> Sticks;
        public NativeArray<float> Lambdas;
        [ReadOnly] public NativeArray<int> BatchStarts;
        public bool LastBatchIsSequential;
        public SubstepContext Context;

        public void Execute()
        {
            int batches = BatchStarts.Length - 1;
            int parallel = batches - (LastBatchIsSequential ? 1 : 0);
            for (int b = 0; b < parallel; b++)
                StickLaneProjection.ProjectBatch(BatchStarts[b], BatchStarts[b + 1], Positions, Displacements, InverseMasses, Sticks, Lambdas, Context);
            if (LastBatchIsSequential)
                StickLaneProjection.ProjectScalar(BatchStarts[batches - 1], BatchStarts[batches], Positions, Displacements, InverseMasses, Sticks, Lambdas, Context);
        }
    }

    /// <summary>Holds every pinned particle at its anchor (forwards to <see cref="PinConstraint.Project"/>).</summary>
    [BurstCompile(FloatMode = FloatMode.Deterministic)]
    public struct ProjectPinsJob : IJob
    {
        [ReadOnly] public NativeArray<float3> Positions;
        public NativeArray<float3> Displacements;
        [ReadOnly] public NativeArray<Pin> Pins;

        public void Execute()
        {
            for (int i = 0; i < Pins.Length; i++)
            {
                Pin pin = Pins[i];
                float3 dx = Displacements[pin.Particle];
                PinConstraint.Project(ref dx, Positions[pin.Particle], pin.Anchor);
                Displacements[pin.Particle] = dx;
            }
        }
    }

    /// <summary>After a substep's iterations, yields or breaks each stick past its limits (forwards to <see cref="StickPlasticity.Apply"/>).</summary>
    [BurstCompile(FloatMode = FloatMode.Deterministic)]
    public struct PlasticityJob : IJobParallelFor
    {
        [ReadOnly] public NativeArray<float3> Positions;
        [ReadOnly] public NativeArray<float3> Displacements;
        [ReadOnly] public NativeArray<float> Lambdas;
        [ReadOnly] public NativeArray<StickLimit> Limits;
        public NativeArray<Stick> Sticks;
        public float InvH;

        public void Execute(int slot)
        {
            Stick s = Sticks[slot];
            float length = math.length(Positions[s.A] + Displacements[s.A] - Positions[s.B] - Displacements[s.B]);
            Sticks[slot] = StickPlasticity.Apply(s, Limits[s.Id], Lambdas[slot], length, InvH);
        }
    }

    /// <summary>Clears the sticks' multipliers at the start of a substep.</summary>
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
