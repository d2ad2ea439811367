namespace OpenPbd.Diagnostics
{
    /// <summary>The energies (J) and the largest stick strain of a particle system at one instant.</summary>
    public struct EnergyReport
    {
        /// <summary>Sum of m |v|^2 / 2 over the particles, with v the mean velocity of the last substep.</summary>
        public double Kinetic;

        /// <summary>Sum of -m g . x over the particles (zero at the origin).</summary>
        public double Gravitational;

        /// <summary>Sum of alpha F^2 / 2 over the active compliant XPBD sticks, F = lambda / h^2 (a rigid or PBD stick stores none).</summary>
        public double Elastic;

        /// <summary>The largest |C| / L over the active sticks with a rest length.</summary>
        public float MaxStrain;

        /// <summary>Kinetic + gravitational + elastic.</summary>
        public double Total => Kinetic + Gravitational + Elastic;
    }
}
