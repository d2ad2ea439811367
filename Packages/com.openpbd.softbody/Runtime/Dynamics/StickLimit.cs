namespace OpenPbd.Dynamics
{
    /// <summary>
    /// Plastic deformation and breaking of a stick (the thesis' section 3.1; JBeam's beamDeform and beamStrength), in N.
    /// After each substep the stick's force F = |lambda| / h^2 is checked: above <see cref="DeformForce"/> the rest length
    /// moves to where the force equals DeformForce (a permanent set: perfect plasticity); above <see cref="BreakForce"/> the
    /// stick breaks and never acts again. Infinity disables either.
    /// </summary>
    public struct StickLimit
    {
        public float DeformForce;
        public float BreakForce;

        public static StickLimit None => new StickLimit { DeformForce = float.PositiveInfinity, BreakForce = float.PositiveInfinity };
    }
}
