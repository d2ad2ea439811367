namespace OpenPbd.Solver
{
    /// <summary>
    /// A constraint solver that can tell, after its BeginFrame, that it has nothing to do in the frame (e.g. no collider in
    /// range): a small body whose added solvers are all idle steps its whole frame as one job (<see cref="StepFrameJob"/>).
    /// A solver that does not implement this counts as busy.
    /// </summary>
    public interface IIdleSolver
    {
        /// <summary>Whether, in the frame begun last, Schedule and ScheduleVelocityPass schedule nothing.</summary>
        bool IsIdle { get; }
    }
}
