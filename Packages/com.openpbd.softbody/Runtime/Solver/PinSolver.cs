using OpenPbd.Dynamics;
using Unity.Jobs;

namespace OpenPbd.Solver
{
    /// <summary>Projects the pins, last in every iteration as in the thesis.</summary>
    public sealed class PinSolver : IConstraintSolver
    {
        public void BeginFrame(VerletParticleSystem system, float frameDt) { }

        public JobHandle ScheduleVelocityPass(VerletParticleSystem system, in SubstepContext context, JobHandle dependsOn) => dependsOn;

        public void EndFrame(VerletParticleSystem system, float frameDt) { }

        public JobHandle Schedule(VerletParticleSystem system, in SubstepContext context, JobHandle dependsOn) =>
            Job(system).Schedule(dependsOn);

        static ProjectPinsJob Job(VerletParticleSystem system) =>
            new ProjectPinsJob { Positions = system.Positions, Displacements = system.Displacements, Pins = system.Pins };
    }
}
