using OpenPbd.Dynamics;
using Unity.Jobs;

namespace OpenPbd.Solver
{
    /// <summary>Projects the system's sticks: one sweep in slot order, or colour batch after colour batch in parallel.</summary>
    public sealed class StickSolver : IConstraintSolver
    {
        /// <summary>Sticks per work item of a parallel batch.</summary>
        public const int InnerLoopBatchCount = 512;

        public void BeginFrame(VerletParticleSystem system, float frameDt) { }

        public JobHandle ScheduleVelocityPass(VerletParticleSystem system, in SubstepContext context, JobHandle dependsOn) => dependsOn;

        public void EndFrame(VerletParticleSystem system, float frameDt) { }

        public void Run(VerletParticleSystem system, in SubstepContext context) =>
            IJobExtensions.Run(Job(system, context, 0, system.StickCount));

        public JobHandle Schedule(VerletParticleSystem system, in SubstepContext context, JobHandle dependsOn)
        {
            JobHandle handle = dependsOn;
            int parallelBatches = system.BatchCount - (system.LastBatchIsSequential ? 1 : 0);
            for (int b = 0; b < parallelBatches; b++)
            {
                int start = system.BatchStart(b), end = system.BatchStart(b + 1);
                handle = IJobParallelForExtensions.Schedule(Job(system, context, start, end), end - start, InnerLoopBatchCount, handle);
            }
            if (system.LastBatchIsSequential)
                handle = IJobExtensions.Schedule(Job(system, context, system.BatchStart(system.BatchCount - 1), system.StickCount), handle);
            return handle;
        }

        static ProjectSticksJob Job(VerletParticleSystem system, in SubstepContext context, int start, int end) => new ProjectSticksJob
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
    }
}
