namespace OpenPbd.Dynamics
{
    /// <summary>How a stick's stiffness is expressed.</summary>
    public enum StickModel : byte
    {
        /// <summary>XPBD (Macklin, Müller, Chentanez 2016): compliance in m/N, independent of substeps and iterations.</summary>
        Xpbd = 0,

        /// <summary>PBD (Müller et al. 2007), the thesis' form: stiffness k in [0, 1] applied per projection.</summary>
        Pbd = 1,

        /// <summary>A damper without a spring (a JBeam beam with beamSpring 0): XPBD in the limit of infinite compliance.</summary>
        Damper = 2,
    }
}
