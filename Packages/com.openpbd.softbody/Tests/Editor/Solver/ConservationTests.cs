using NUnit.Framework;
using OpenPbd.Dynamics;
using OpenPbd.Solver;
using Unity.Jobs.LowLevel.Unsafe;
using Unity.Mathematics;

namespace OpenPbd.Editor.Tests.Solver
{
    /// <summary>Conservation laws and determinism.</summary>
    public class ConservationTests
    {
        static double[] Momentum(SoftbodySimulation sim)
        {
            var p = new double[3];
            for (int i = 0; i < sim.System.ParticleCount; i++)
                for (int k = 0; k < 3; k++) p[k] += (double)sim.System.Masses[i] * sim.Velocity(i)[k];
            return p;
        }

        [TestCase(SolverMode.Sequential)]
        [TestCase(SolverMode.Colored)]
        public void FreeSpinningBodyOfUnequalMassesConservesLinearMomentum(SolverMode mode)
        {
            var particles = new[]
            {
                Bodies.At(new float3(0f, 0f, 0f), 1f), Bodies.At(new float3(1f, 0f, 0f), 2f),
                Bodies.At(new float3(0f, 1f, 0f), 3f), Bodies.At(new float3(0f, 0f, 1f), 4f),
            };
            var sticks = new[]
            {
                Bodies.Xpbd(0, 1, 1f, 1e-4f, 2f), Bodies.Xpbd(0, 2, 1f, 1e-4f, 2f), Bodies.Xpbd(0, 3, 1f, 1e-4f, 2f),
                Bodies.Xpbd(1, 2, math.sqrt(2f), 1e-4f, 2f), Bodies.Xpbd(1, 3, math.sqrt(2f), 0f), Bodies.Xpbd(2, 3, math.sqrt(2f), 1e-4f, 2f),
            };
            var settings = Bodies.Settings(1f / 60f, 8, 2, float3.zero);
            settings.Mode = mode;
            using var sim = new SoftbodySimulation(new VerletParticleSystem(particles, sticks, null), settings);
            var spin = new float3(0.3f, 2f, -1f);
            for (int i = 0; i < 4; i++) sim.SetVelocity(i, new float3(1f, 0.5f, 0f) + math.cross(spin, particles[i].Position));
            double[] p0 = Momentum(sim);
            for (int f = 0; f < 600; f++) sim.Step();
            double[] p1 = Momentum(sim);
            double drift = System.Math.Sqrt(System.Math.Pow(p1[0] - p0[0], 2) + System.Math.Pow(p1[1] - p0[1], 2) + System.Math.Pow(p1[2] - p0[2], 2));
            double size = System.Math.Sqrt(p0[0] * p0[0] + p0[1] * p0[1] + p0[2] * p0[2]);
            Assert.That(drift / size, Is.LessThan(1e-5));
        }

        [Test]
        public void ColoredSolveIsBitIdenticalOnOneAndOnAllThreads()
        {
            float3[] Run(int workers)
            {
                int saved = JobsUtility.JobWorkerCount;
                JobsUtility.JobWorkerCount = workers;
                try
                {
                    var s = Bodies.Settings(1f / 60f, 4, 2, new float3(0f, -9.81f, 0f));
                    s.Mode = SolverMode.Colored;
                    using var sim = new SoftbodySimulation(Bodies.Cloth(48, 0.02f, 1e-6f), s);
                    for (int f = 0; f < 30; f++) sim.Step();
                    return sim.System.Positions.ToArray();
                }
                finally { JobsUtility.JobWorkerCount = saved; }
            }

            float3[] one = Run(0), all = Run(JobsUtility.JobWorkerMaximumCount);
            for (int i = 0; i < one.Length; i++)
                Assert.That(math.all(math.asint(one[i]) == math.asint(all[i])), Is.True, $"particle {i}: {one[i]} vs {all[i]}");
        }

        [Test]
        public void ColorBatchesShareNoParticle()
        {
            using var system = Bodies.Cloth(33, 0.01f, 0f);
            system.OrderSticks(SolverMode.Colored);
            var starts = new int[system.BatchCount + 1];
            for (int b = 0; b <= system.BatchCount; b++) starts[b] = system.BatchStart(b);
            Assert.That(StickColoring.BatchesAreIndependent(system.Sticks.ToArray(), starts, system.ParticleCount, system.LastBatchIsSequential), Is.True);
            Assert.That(system.BatchCount, Is.LessThanOrEqualTo(6), "a grid needs few colours");
            for (int id = 0; id < system.StickCount; id++) Assert.That(system.Sticks[system.StickSlot(id)].Id, Is.EqualTo(id));
        }

        [Test]
        public void HubWithMoreThan64SticksOverflowsIntoASequentialBatch()
        {
            var particles = new Particle[80];
            var sticks = new Stick[79];
            for (int i = 0; i < 80; i++) particles[i] = Bodies.At(new float3(i, 0f, 0f));
            for (int i = 1; i < 80; i++) sticks[i - 1] = Bodies.Xpbd(0, i, i, 0f);
            using var system = new VerletParticleSystem(particles, sticks, null);
            system.OrderSticks(SolverMode.Colored);
            Assert.That(system.LastBatchIsSequential, Is.True);
            Assert.That(system.BatchCount, Is.EqualTo(65));
        }
    }
}
