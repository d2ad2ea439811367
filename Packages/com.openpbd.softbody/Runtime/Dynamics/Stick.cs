namespace OpenPbd.Dynamics
{
    /// <summary>
    /// A distance constraint between particles A and B (the thesis' Stick) with its material: XPBD compliance and
    /// damping, or PBD stiffness. <see cref="Id"/> is the stick's index as it was added, kept when the solver reorders
    /// sticks into colour batches.
    /// </summary>
    public struct Stick
    {
        /// <summary>Index of the first particle.</summary>
        public int A;

        /// <summary>Index of the second particle.</summary>
        public int B;

        /// <summary>Rest length in metres.</summary>
        public float RestLength;

        /// <summary>XPBD compliance alpha = 1 / stiffness, in m/N (0 = rigid).</summary>
        public float Compliance;

        /// <summary>XPBD damping coefficient beta, in N s/m (Macklin et al. 2016, eq. 26).</summary>
        public float Damping;

        /// <summary>PBD stiffness k in [0, 1] (used when <see cref="Model"/> is <see cref="StickModel.Pbd"/>).</summary>
        public float Stiffness;

        /// <summary>Which side of the rest length the stick resists.</summary>
        public StickKind Kind;

        /// <summary>XPBD or PBD.</summary>
        public StickModel Model;

        /// <summary>The stick's index in the order it was added.</summary>
        public int Id;
    }
}
