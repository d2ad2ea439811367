using Unity.Mathematics;

namespace OpenPbd.Solver
{
    /// <summary>What a constraint projection needs to know about the current substep.</summary>
    public struct SubstepContext
    {
        /// <summary>Substep length h (s).</summary>
        public float H;

        /// <summary>Time from the start of the frame to the start of this substep (s).</summary>
        public float Time;

        /// <summary>1 / H (1/s).</summary>
        public float InvH;

        /// <summary>Length of the substep before (s), for time-corrected Verlet.</summary>
        public float HPrevious;

        /// <summary>Gauss-Seidel sweeps per substep.</summary>
        public int Iterations;

        /// <summary>Gravity (m/s^2).</summary>
        public float3 Gravity;

        /// <summary>Whether PBD stiffness gets Müller's iteration correction.</summary>
        public bool CorrectPbdStiffness;

        /// <summary>How the sticks are projected: in slot order on one thread, or colour batch after colour batch.</summary>
        public SolverMode Mode;
    }
}
