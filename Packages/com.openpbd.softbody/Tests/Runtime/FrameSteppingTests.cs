using System.Collections;
using NUnit.Framework;
using OpenPbd.Dynamics;
using OpenPbd.Solver;
using Unity.Mathematics;
using UnityEngine;
using UnityEngine.TestTools;

namespace OpenPbd.Tests
{
    /// <summary>PlayMode: the simulation driven once per rendered frame with the engine's frame time.</summary>
    public class FrameSteppingTests
    {
        [UnityTest]
        public IEnumerator PendulumDrivenByFrameTimeKeepsItsLengthAndSwingsDown()
        {
            var particles = new[]
            {
                new Particle { Position = float3.zero, Mass = 1f },
                new Particle { Position = new float3(1f, 0f, 0f), Mass = 1f },
            };
            var sticks = new[] { new Stick { A = 0, B = 1, RestLength = 1f, Model = StickModel.Xpbd, Stiffness = 1f } };
            using var sim = new SoftbodySimulation(new VerletParticleSystem(particles, sticks, new[] { new Pin { Particle = 0 } }), SolverSettings.Default);
            float lowest = 0f;
            for (int frame = 0; frame < 60; frame++)
            {
                sim.Step(Time.deltaTime);
                lowest = math.min(lowest, sim.System.Positions[1].y);
                Assert.That(math.length(sim.System.Positions[1]), Is.EqualTo(1f).Within(1e-4f), $"frame {frame}");
                yield return null;
            }
            // A rigid pendulum released horizontally passes the bottom (y = -1) after about a quarter period (~0.6 s).
            Assert.That(lowest, Is.LessThan(-0.99f));
            Assert.That(sim.Time, Is.EqualTo(60.0 * Time.deltaTime).Within(1e-4));
        }
    }
}
