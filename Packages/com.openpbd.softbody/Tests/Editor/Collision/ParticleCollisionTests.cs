using NUnit.Framework;
using OpenPbd.Collision;
using OpenPbd.Dynamics;
using OpenPbd.Editor.Tests.Solver;
using OpenPbd.Solver;
using Unity.Mathematics;

namespace OpenPbd.Editor.Tests.Collision
{
    public class ParticleCollisionTests
    {
        [Test]
        public void ApproachingParticlesStopAtTheSumOfTheirRadii()
        {
            var particles = new[]
            {
                new Particle { Position = new float3(-0.5f, 0f, 0f), Mass = 1f, Radius = 0.1f },
                new Particle { Position = new float3(0.5f, 0f, 0f), Mass = 3f, Radius = 0.2f },
            };
            var system = new VerletParticleSystem(particles, null, null);
            using var pairs = new ParticleCollisionSolver(system, 0.05f);
            using var sim = new SoftbodySimulation(system, Bodies.Settings(1f / 60f, 10, 1, float3.zero));
            sim.AddConstraintSolver(pairs);
            sim.SetVelocity(0, new float3(1f, 0f, 0f));
            sim.SetVelocity(1, new float3(-1f, 0f, 0f));
            double momentum = 1.0 * 1f - 3.0 * 1f;
            for (int f = 0; f < 60; f++)
            {
                sim.Step();
                Assert.That(math.distance(system.Positions[0], system.Positions[1]), Is.GreaterThanOrEqualTo(0.3f - 1e-4f), $"frame {f}");
            }
            Assert.That(1.0 * sim.Velocity(0).x + 3.0 * sim.Velocity(1).x, Is.EqualTo(momentum).Within(1e-4), "momentum is conserved");
        }

        [Test]
        public void ParticlesJoinedByAStickIgnoreEachOther()
        {
            var particles = new[] { new Particle { Position = float3.zero, Mass = 1f, Radius = 0.1f }, new Particle { Position = new float3(0.05f, 0f, 0f), Mass = 1f, Radius = 0.1f } };
            var system = new VerletParticleSystem(particles, new[] { Bodies.Xpbd(0, 1, 0.05f, 0f) }, null);
            using var pairs = new ParticleCollisionSolver(system, 0.1f);
            using var sim = new SoftbodySimulation(system, Bodies.Settings(1f / 60f, 4, 1, float3.zero));
            sim.AddConstraintSolver(pairs);
            for (int f = 0; f < 30; f++) sim.Step();
            Assert.That(math.distance(system.Positions[0], system.Positions[1]), Is.EqualTo(0.05f).Within(1e-5f));
        }

        [Test]
        public void FoldedRopeDoesNotPassThroughItself()
        {
            // A rope of 30 particles falls onto a plane in a heap: no two non-neighbours end closer than their diameters.
            var particles = new Particle[30];
            var sticks = new Stick[29];
            for (int i = 0; i < 30; i++) particles[i] = new Particle { Position = new float3(0.02f * (i % 5), 0.3f + 0.05f * (i / 5), 0.02f * (i % 3)), Mass = 0.1f, Radius = 0.02f };
            for (int i = 0; i < 29; i++) sticks[i] = Bodies.Xpbd(i, i + 1, math.distance(particles[i].Position, particles[i + 1].Position), 1e-5f, 0.1f);
            var system = new VerletParticleSystem(particles, sticks, null);
            using var pairs = new ParticleCollisionSolver(system, 0.02f);
            using var ground = new CollisionSolver(new[] { CollisionBodies.Ground() }, CollisionSettings.Default);
            using var sim = new SoftbodySimulation(system, Bodies.Settings(1f / 60f, 10, 2, new float3(0f, -9.81f, 0f)));
            sim.AddConstraintSolver(pairs);
            sim.AddConstraintSolver(ground);
            for (int f = 0; f < 120; f++) sim.Step();
            for (int i = 0; i < 30; i++)
                for (int j = i + 2; j < 30; j++)
                    Assert.That(math.distance(system.Positions[i], system.Positions[j]), Is.GreaterThan(0.04f * 0.9f), $"particles {i} and {j}");
        }
    }
}
