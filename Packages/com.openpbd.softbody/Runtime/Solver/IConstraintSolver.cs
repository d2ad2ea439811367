using OpenPbd.Dynamics;
using Unity.Jobs;

namespace OpenPbd.Solver
{
    /// <summary>
    /// The extension point of the solver loop: a kind of constraint projected once per Gauss-Seidel iteration, after the
    /// sticks and before the pins (add it with <see cref="SoftbodySimulation.AddConstraintSolver"/>). A projection corrects
    /// <see cref="VerletParticleSystem.Displacements"/>: a particle is at Positions + Displacements during the substep.
    /// </summary>
    public interface IConstraintSolver
    {
        /// <summary>Once per frame before the substeps (e.g. to gather collision candidates for the frame).</summary>
        void BeginFrame(VerletParticleSystem system, float frameDt);

        /// <summary>
        /// Schedules one projection of the constraints after <paramref name="dependsOn"/>: in the order the thesis gives
        /// on one thread (<see cref="SolverMode.Sequential"/>), or in parallel where the constraints allow it
        /// (<see cref="SolverMode.Colored"/>, <see cref="SubstepContext.Mode"/>).
        /// </summary>
        JobHandle Schedule(VerletParticleSystem system, in SubstepContext context, JobHandle dependsOn);

        /// <summary>
        /// After the substep's positions and velocities are committed: schedules a velocity pass (e.g. restitution, Müller
        /// et al. 2020) after <paramref name="dependsOn"/>; a solver without one returns <paramref name="dependsOn"/>.
        /// </summary>
        JobHandle ScheduleVelocityPass(VerletParticleSystem system, in SubstepContext context, JobHandle dependsOn);

        /// <summary>Once per frame after the substeps (e.g. to move kinematic colliders by the frame's motion).</summary>
        void EndFrame(VerletParticleSystem system, float frameDt);
    }
}
