namespace OpenPbd.Solver
{
    /// <summary>What one <see cref="SoftbodySimulation.Step(float)"/> did.</summary>
    public struct FrameStep
    {
        /// <summary>Time simulated (s): the frame dt, or <see cref="SolverSettings.MaxFrameDt"/> when the frame was longer.</summary>
        public float SimulatedDt;

        /// <summary>Substeps run.</summary>
        public int Substeps;

        /// <summary>Substep length (s).</summary>
        public float H;

        /// <summary>Whether the frame was clamped to MaxFrameDt.</summary>
        public bool Clamped;
    }
}
