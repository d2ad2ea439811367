namespace OpenPbd.Lattice
{
    /// <summary>How <see cref="MeshLattice"/> fills a mesh: the resolution, the material and whether only the shell is kept.</summary>
    public struct LatticeSettings
    {
        /// <summary>Lattice spacing s in m (the size of a cell; the scene's choice of detail).</summary>
        public float Spacing;
        /// <summary>Density rho in kg/m^3: the body's mass is rho times the mesh's volume.</summary>
        public float Density;
        /// <summary>XPBD compliance of every stick in m/N (0 = rigid).</summary>
        public float Compliance;
        /// <summary>XPBD damping of every stick in N s/m.</summary>
        public float Damping;
        /// <summary>Keep only the cells on the surface (a shell one cell thick) instead of the whole volume.</summary>
        public bool SurfaceOnly;

        /// <summary>Spacing 0.1 m, density 1000 kg/m^3 (water), rigid undamped sticks, a full volume.</summary>
        public static LatticeSettings Default => new LatticeSettings { Spacing = 0.1f, Density = 1000f };
    }
}
