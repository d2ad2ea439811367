namespace OpenPbd.Solver
{
    /// <summary>How sticks are projected each iteration.</summary>
    public enum SolverMode : byte
    {
        /// <summary>The thesis' plain Gauss-Seidel: every stick in the order it was added, on one thread.</summary>
        Sequential = 0,

        /// <summary>
        /// Gauss-Seidel over colour batches: sticks are grouped so that no two in a batch share a particle, and each batch
        /// runs as a parallel job. Results are bit-identical for any thread count.
        /// </summary>
        Colored = 1,
    }
}
