using OpenPbd.Dynamics;
using Unity.Jobs;
using Unity.Jobs.LowLevel.Unsafe;

namespace OpenPbd.Solver
{
    /// <summary>How <see cref="StickSolver"/> schedules a colour-batched sweep.</summary>
    public enum StickScheduling
    {
        /// <summary><see cref="StickScheduling.OneJob"/> below <see cref="StickSolver.OneJobBelowSticks"/> sticks or without worker threads, else <see cref="StickScheduling.JobPerBatch"/>.</summary>
        Auto = 0,

        /// <summary>One job per sweep running every batch in turn on one thread.</summary>
        OneJob = 1,

        /// <summary>A parallel-for job per colour batch (lane groups shared among the worker threads), the overflow batch as one job.</summary>
        JobPerBatch = 2,
    }

    /// <summary>
    /// Projects the system's sticks: one scalar Gauss-Seidel sweep in slot order as one job (sequential mode), or colour
    /// batch after colour batch, each in lanes of four sticks (<see cref="StickLaneProjection"/>, colored mode). The
    /// lane kernel is bit-identical to the scalar one and the sticks of a batch share no particle, so the colored result
    /// does not depend on the scheduling or the number of threads.
    /// </summary>
    public sealed class StickSolver : IConstraintSolver
    {
        /// <summary>Sticks per index of a colour batch's parallel job (a multiple of the four lanes).</summary>
        public const int SticksPerJobIndex = 512;

        /// <summary>
        /// Below this many sticks <see cref="StickScheduling.Auto"/> runs a sweep as one job: scheduling a job per colour
        /// batch costs more than sharing the work saves (measured crossover on 2 cores, see the performance manual).
        /// </summary>
        public const int OneJobBelowSticks = 2048;

        /// <summary>How colored sweeps are scheduled (default <see cref="StickScheduling.Auto"/>).</summary>
        public StickScheduling Scheduling { get; set; }

        /// <summary>Whether a colored sweep of <paramref name="stickCount"/> sticks runs as one job under <paramref name="scheduling"/> with <paramref name="workers"/> worker threads.</summary>
        public static bool UsesOneJob(StickScheduling scheduling, int stickCount, int workers) =>
            scheduling == StickScheduling.OneJob || (scheduling == StickScheduling.Auto && (workers == 0 || stickCount < OneJobBelowSticks));

        public void BeginFrame(VerletParticleSystem system, float frameDt) { }

        public JobHandle ScheduleVelocityPass(VerletParticleSystem system, in SubstepContext context, JobHandle dependsOn) => dependsOn;

        public void EndFrame(VerletParticleSystem system, float frameDt) { }

        public JobHandle Schedule(VerletParticleSystem system, in SubstepContext context, JobHandle dependsOn)
        {
            if (context.Mode == SolverMode.Sequential)
                return IJobExtensions.Schedule(ProjectSticksJob.Over(system, context, 0, system.StickCount), dependsOn);
            if (UsesOneJob(Scheduling, system.StickCount, JobsUtility.JobWorkerCount))
                return IJobExtensions.Schedule(new ProjectStickBatchesJob
                {
                    Positions = system.Positions,
                    Displacements = system.Displacements,
                    InverseMasses = system.InverseMasses,
                    Sticks = system.Sticks,
                    Lambdas = system.Lambdas,
                    BatchStarts = system.BatchStartSlots,
                    LastBatchIsSequential = system.LastBatchIsSequential,
                    Context = context,
                }, dependsOn);
            JobHandle handle = dependsOn;
            int parallelBatches = system.BatchCount - (system.LastBatchIsSequential ? 1 : 0);
            for (int b = 0; b < parallelBatches; b++)
            {
                int start = system.BatchStart(b), end = system.BatchStart(b + 1);
                handle = IJobParallelForExtensions.Schedule(ProjectStickLanesJob.Over(system, context, start, end), ProjectStickLanesJob.Indices(start, end), 1, handle);
            }
            if (system.LastBatchIsSequential)
                handle = IJobExtensions.Schedule(ProjectSticksJob.Over(system, context, system.BatchStart(system.BatchCount - 1), system.StickCount), handle);
            return handle;
        }
    }
}
