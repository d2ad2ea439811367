using NUnit.Framework;
using OpenPbd.Diagnostics;
using OpenPbd.Dynamics;
using OpenPbd.Editor.Tests.Solver;
using OpenPbd.Solver;
using Unity.Mathematics;

namespace OpenPbd.Editor.Tests.Diagnostics
{
    public class EnergyTests
    {
        [Test]
        public void SettledSpringStoresHalfKTimesElongationSquared()
        {
            const float alpha = 1e-3f, m = 2f, g = 10f;
            var particles = new[] { Bodies.At(float3.zero), Bodies.At(new float3(0f, -0.1f, 0f), m) };
            var sticks = new[] { Bodies.Xpbd(0, 1, 0.1f, alpha, 2f * math.sqrt(m / alpha)) };
            using var sim = new SoftbodySimulation(new VerletParticleSystem(particles, sticks, new[] { new Pin { Particle = 0 } }),
                Bodies.Settings(1f / 60f, 10, 1, new float3(0f, -g, 0f)));
            for (int f = 0; f < 600; f++) sim.Step();
            var e = Energy.Measure(sim.System, sim.Settings.Gravity, sim.PreviousSubstep);
            double elongation = m * g * alpha;
            Assert.That(e.Elastic, Is.EqualTo(0.5 * elongation * elongation / alpha).Within(1e-3 * 0.5 * elongation * elongation / alpha));
            Assert.That(e.MaxStrain, Is.EqualTo(elongation / 0.1).Within(1e-3 * elongation / 0.1));
            Assert.That(e.Kinetic, Is.LessThan(1e-9));
            Assert.That(e.Gravitational, Is.EqualTo(-m * g * (0.1 + elongation)).Within(1e-4), "-m g . x with x below the origin");
        }

        [Test]
        public void FreeFallTradesGravitationalForKineticEnergy()
        {
            using var sim = new SoftbodySimulation(new VerletParticleSystem(new[] { Bodies.At(new float3(0f, 10f, 0f), 3f) }, null, null),
                Bodies.Settings(1f / 64f, 1, 1, new float3(0f, -8f, 0f)));
            var start = Energy.Measure(sim.System, sim.Settings.Gravity, sim.PreviousSubstep);
            for (int f = 0; f < 64; f++) sim.Step();
            var end = Energy.Measure(sim.System, sim.Settings.Gravity, sim.PreviousSubstep);
            // Verlet's mean velocity lags half a substep, so the kinetic energy does too: within m g^2 t h.
            Assert.That(end.Total, Is.EqualTo(start.Total).Within(3.0 * 64.0 * 1.0 / 64.0 + 1e-3));
            Assert.That(end.Kinetic, Is.GreaterThan(90.0), "m g^2 t^2 / 2 = 96 J after 1 s");
        }
    }
}
