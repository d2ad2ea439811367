using OpenPbd.Constraints;
using OpenPbd.Dynamics;
using Unity.Burst;
using Unity.Collections;
using Unity.Jobs;
using Unity.Mathematics;

namespace OpenPbd.Solver
{
    /// <summary>
    /// Every substep of a frame as one job, for a body whose phase jobs would all run one after another on one thread
    /// anyway (<see cref="SoftbodySimulation.StepsFrameAsOneJob"/>): per substep the prediction, the multipliers cleared,
    /// the iterations (sticks, then pins), the yield pass and the commit, each by the phase job's own Execute, so the
    /// result is bit for bit the phase-by-phase one with one job scheduled instead of about five per substep; then the
    /// frame's <see cref="ParticleSummary"/> (<see cref="SummarizeParticlesJob"/>).
    /// </summary>
    [BurstCompile(FloatMode = FloatMode.Deterministic)]
    public struct StepFrameJob : IJob
    {
        public NativeArray<float3> Positions;
        public NativeArray<float3> Velocities;
        public NativeArray<float3> Displacements;
        [ReadOnly] public NativeArray<float3> Forces;
        [ReadOnly] public NativeArray<float> InverseMasses;
        public NativeArray<Stick> Sticks;
        public NativeArray<float> Lambdas;
        [ReadOnly] public NativeArray<int> BatchStarts;
        [ReadOnly] public NativeArray<Pin> Pins;
        [ReadOnly] public NativeArray<StickLimit> Limits;
        [ReadOnly] public NativeArray<float> Radii;
        [WriteOnly] public NativeArray<ParticleSummary> Summary;

        /// <summary>The first substep's context; later substeps start at Time = s H with HPrevious = H.</summary>
        public SubstepContext First;
        public int Substeps;
        public float Drag;
        public float MaxSpeed;
        public bool LastBatchIsSequential;

        /// <summary>Whether the yield pass runs (some stick can yield or break).</summary>
        public bool Plastic;

        /// <summary>The radius a particle counts with at least in the frame's <see cref="ParticleSummary"/>.</summary>
        public float SummaryRadius;

        public void Execute()
        {
            SubstepContext context = First;
            for (int s = 0; s < Substeps; s++)
            {
                context.Time = s * context.H;
                if (s > 0) context.HPrevious = context.H;
                var integrate = new IntegrateJob { Velocities = Velocities, Forces = Forces, InverseMasses = InverseMasses, Displacements = Displacements, Context = context, Drag = Drag, MaxSpeed = MaxSpeed };
                for (int i = 0; i < Positions.Length; i++) integrate.Execute(i);
                new ClearLambdasJob { Lambdas = Lambdas }.Execute();
                for (int it = 0; it < context.Iterations; it++)
                {
                    ProjectSticks(context);
                    new ProjectPinsJob { Positions = Positions, Displacements = Displacements, Pins = Pins }.Execute();
                }
                if (Plastic)
                {
                    var plasticity = new PlasticityJob { Positions = Positions, Displacements = Displacements, Lambdas = Lambdas, Limits = Limits, Sticks = Sticks, InvH = context.InvH };
                    for (int slot = 0; slot < Sticks.Length; slot++) plasticity.Execute(slot);
                }
                var commit = new CommitJob { Positions = Positions, Velocities = Velocities, Displacements = Displacements, H = context.H };
                for (int i = 0; i < Positions.Length; i++) commit.Execute(i);
            }
            new SummarizeParticlesJob { Positions = Positions, Velocities = Velocities, Radii = Radii, DefaultRadius = SummaryRadius, Summary = Summary }.Execute();
        }

        void ProjectSticks(in SubstepContext context)
        {
            if (context.Mode == SolverMode.Sequential)
                new ProjectSticksJob { Positions = Positions, Displacements = Displacements, InverseMasses = InverseMasses, Sticks = Sticks, Lambdas = Lambdas, Context = context, Start = 0, End = Sticks.Length }.Execute();
            else
                new ProjectStickBatchesJob { Positions = Positions, Displacements = Displacements, InverseMasses = InverseMasses, Sticks = Sticks, Lambdas = Lambdas, BatchStarts = BatchStarts, LastBatchIsSequential = LastBatchIsSequential, Context = context }.Execute();
        }
    }
}
