using System;
using System.Runtime.CompilerServices;
using System.Runtime.InteropServices;
using OpenPbd.Dynamics;

namespace OpenPbd.Cli
{
    /// <summary>
    /// The C reference's natural-order Gauss-Seidel loop (../shared/bench/pbdbench.c, solve_gs) in C# on its data layout:
    /// one 16-byte record per particle (x, y, z and the inverse mass w) and per constraint (a, b, rest, compliance),
    /// positions corrected in place. The bench times it beside the package's sequential sweep in the same process, so the
    /// two ratios tell apart what the .NET JIT costs on the reference's own loop (this against gcc) and what the package's
    /// kernel costs on top (the sequential sweep against this). Bench code, never in the package.
    /// </summary>
    sealed class ReferenceLoop
    {
        struct ParticleRecord { public float X, Y, Z, W; }
        struct ConstraintRecord { public int A, B; public float Rest, Compliance; }

        readonly ParticleRecord[] _particles;
        readonly ConstraintRecord[] _constraints;
        readonly float[] _lambdas;
        readonly float _inverseH2;

        /// <summary>The reference's layout of <paramref name="system"/>'s particles and XPBD sticks in slot order, substep <paramref name="h"/>.</summary>
        public ReferenceLoop(VerletParticleSystem system, float h)
        {
            _particles = new ParticleRecord[system.ParticleCount];
            for (int i = 0; i < _particles.Length; i++)
                _particles[i] = new ParticleRecord { X = system.Positions[i].x, Y = system.Positions[i].y, Z = system.Positions[i].z, W = system.InverseMasses[i] };
            _constraints = new ConstraintRecord[system.StickCount];
            for (int s = 0; s < _constraints.Length; s++)
            {
                Stick stick = system.Sticks[s];
                _constraints[s] = new ConstraintRecord { A = stick.A, B = stick.B, Rest = stick.RestLength, Compliance = stick.Compliance };
            }
            _lambdas = new float[_constraints.Length];
            _inverseH2 = 1f / (h * h);
        }

        public int ConstraintCount => _constraints.Length;

        /// <summary>Particle <paramref name="i"/>'s position (m).</summary>
        public Unity.Mathematics.float3 Position(int i) => new Unity.Mathematics.float3(_particles[i].X, _particles[i].Y, _particles[i].Z);

        /// <summary>One sweep, statement for statement as solve_gs (no bounds checks, as C has none).</summary>
        [MethodImpl(MethodImplOptions.NoInlining)]
        public void Sweep()
        {
            ref ParticleRecord p = ref MemoryMarshal.GetArrayDataReference(_particles);
            ref ConstraintRecord c = ref MemoryMarshal.GetArrayDataReference(_constraints);
            ref float lambda = ref MemoryMarshal.GetArrayDataReference(_lambdas);
            for (int i = 0; i < _constraints.Length; i++)
            {
                ref ConstraintRecord ci = ref Unsafe.Add(ref c, i);
                ref ParticleRecord p0 = ref Unsafe.Add(ref p, ci.A);
                ref ParticleRecord p1 = ref Unsafe.Add(ref p, ci.B);
                float dx = p1.X - p0.X, dy = p1.Y - p0.Y, dz = p1.Z - p0.Z;
                float len = MathF.Sqrt(dx * dx + dy * dy + dz * dz);
                float alphaTilde = ci.Compliance * _inverseH2;
                float w = p0.W + p1.W + alphaTilde;
                if (len < 1e-12f || w <= 0f) continue;
                ref float li = ref Unsafe.Add(ref lambda, i);
                float deltaLambda = (-(len - ci.Rest) - alphaTilde * li) / w;
                li += deltaLambda;
                float s = deltaLambda / len;
                p0.X -= p0.W * s * dx; p0.Y -= p0.W * s * dy; p0.Z -= p0.W * s * dz;
                p1.X += p1.W * s * dx; p1.Y += p1.W * s * dy; p1.Z += p1.W * s * dz;
            }
        }
    }
}
