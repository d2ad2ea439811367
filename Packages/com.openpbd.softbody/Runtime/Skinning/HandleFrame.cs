namespace OpenPbd.Skinning
{
    /// <summary>How much of a skin handle's rotation its rest neighbourhood determines.</summary>
    public enum HandleFrame
    {
        /// <summary>At least 2 non-collinear stick neighbours: the full rotation is extracted.</summary>
        Rotation,
        /// <summary>
        /// Neighbours along one line only (a chain, a rope's end): A has rank 1, and the extraction turns the rest axis
        /// onto the current one by the smallest change from last frame's rotation, keeping its twist about the axis.
        /// </summary>
        Axis,
        /// <summary>No stick neighbour (an isolated particle): A = 0 and the handle keeps its rotation (identity from the bind).</summary>
        None,
    }
}
