using System.Collections;
using System.Collections.Generic;
using NUnit.Framework;
using OpenPbd.Components;
using UnityEngine;
using UnityEngine.TestTools;

namespace OpenPbd.Tests.Components
{
    /// <summary>
    /// PlayMode: <see cref="SoftbodyWorld"/> steps every body once per fixed step in one schedule, skips the sleeping ones,
    /// and makes bodies in different systems collide: two jelly cubes flying at each other bounce off, and pass through
    /// each other with the world off (the control). Work is counted, never timed.
    /// </summary>
    public class SoftbodyWorldTests
    {
        SoftbodyScene m_Scene;

        [SetUp] public void SetUp() => m_Scene = new SoftbodyScene();

        [TearDown]
        public void TearDown()
        {
            m_Scene.Dispose();
            SoftbodyWorld.Enabled = true;
        }

        /// <summary>Radius 0.07 m on a 0.125 m lattice: particles of one cube cannot slip between those of another.</summary>
        static SoftbodySettings Settings(bool sleeping = false)
        {
            var s = SoftbodySettings.Default;
            s.particleRadius = 0.07f;
            s.substeps = 10;
            s.sleeping = sleeping;
            return s;
        }

        static float Highest(Softbody body)
        {
            float y = float.NegativeInfinity;
            for (int i = 0; i < body.ParticleCount; i++) y = Mathf.Max(y, body.GetPosition(i).y);
            return y;
        }

        [UnityTest] public IEnumerator TheBoundsHoldTheDefaultRadiusSteppedTogether() => BoundsHoldTheDefaultRadius(true);
        [UnityTest] public IEnumerator TheBoundsHoldTheDefaultRadiusSteppedAlone() => BoundsHoldTheDefaultRadius(false);

        /// <summary>A falling cube's WorldBounds after each step are its particles' bounds grown by the collision default radius, as the main thread computes them.</summary>
        IEnumerator BoundsHoldTheDefaultRadius(bool world)
        {
            SoftbodyWorld.Enabled = world;
            var settings = Settings();
            settings.particleRadius = 0f; // the lattice's particles keep radius 0, the collision default radius counts
            var body = m_Scene.Cube(new Vector3(0f, 2f, 0f), 0.5f, 0.125f, 1e-6f, settings);
            float radius = settings.ToCollisionSettings().DefaultRadius;
            Assert.That(radius, Is.GreaterThan(0f));
            for (int f = 0; f < 5; f++)
            {
                yield return SoftbodyScene.FixedSteps(1);
                var particles = body.Particles;
                var expected = Solver.SleepPolicy.Bounds(particles.Positions.AsReadOnly(), particles.Radii.AsReadOnly(), body.settings.ToCollisionSettings().DefaultRadius, particles.Origin);
                Assert.That(body.WorldBounds.Min, Is.EqualTo(expected.Min), $"step {f}: min");
                Assert.That(body.WorldBounds.Max, Is.EqualTo(expected.Max), $"step {f}: max");
            }
            float low = float.PositiveInfinity, high = float.NegativeInfinity;
            for (int i = 0; i < body.ParticleCount; i++)
            {
                low = Mathf.Min(low, body.LocalPositions[i].y);
                high = Mathf.Max(high, body.LocalPositions[i].y);
                Assert.That(body.Particles.Radii[i], Is.LessThan(radius), $"particle {i}: the default radius is the larger");
            }
            Assert.That(body.WorldBounds.Max.y - body.WorldBounds.Min.y, Is.EqualTo(high - low + 2 * radius).Within(1e-4), "the particles' height and twice the default radius");
        }

        [UnityTest] public IEnumerator EveryBodyIsSteppedOncePerFixedStepInOneSchedule() => EveryBodyStepsOncePerFixedStep(true);
        [UnityTest] public IEnumerator WithTheWorldOffEveryBodyStillStepsOncePerFixedStep() => EveryBodyStepsOncePerFixedStep(false);

        IEnumerator EveryBodyStepsOncePerFixedStep(bool world)
        {
            SoftbodyWorld.Enabled = world;
            var bodies = new List<Softbody>();
            for (int k = 0; k < 5; k++) bodies.Add(m_Scene.Cube(new Vector3(3f * k, 2f, 0f), 0.5f, 0.125f, 1e-6f, Settings()));
            yield return SoftbodyScene.FixedSteps(1);
            var frames = new List<int>();
            foreach (var b in bodies) frames.Add(b.Simulation.Frame);
            yield return SoftbodyScene.FixedSteps(10);
            for (int k = 0; k < bodies.Count; k++) Assert.That(bodies[k].Simulation.Frame, Is.EqualTo(frames[k] + 10), $"body {k}: one step per fixed step");
            if (world) Assert.That(SoftbodyWorld.LastSteppedBodies, Is.EqualTo(5), "all five in the world's last step");
        }

        /// <summary>A solver whose scheduling fails while <see cref="Throw"/> is set (a stand-in for a bad collider).</summary>
        sealed class FailingSolver : Solver.IConstraintSolver
        {
            public bool Throw = true;
            public void BeginFrame(Dynamics.VerletParticleSystem system, float frameDt) { }
            public Unity.Jobs.JobHandle Schedule(Dynamics.VerletParticleSystem system, in Solver.SubstepContext context, Unity.Jobs.JobHandle dependsOn) =>
                Throw ? throw new System.InvalidOperationException("scheduling failed") : dependsOn;
            public Unity.Jobs.JobHandle ScheduleVelocityPass(Dynamics.VerletParticleSystem system, in Solver.SubstepContext context, Unity.Jobs.JobHandle dependsOn) => dependsOn;
            public void EndFrame(Dynamics.VerletParticleSystem system, float frameDt) { }
        }

        [UnityTest]
        public IEnumerator ABodyThatFailsToScheduleStopsItselfOnlyAndTheOthersEndTheirSteps()
        {
            var bodies = new List<Softbody>();
            for (int k = 0; k < 3; k++) bodies.Add(m_Scene.Cube(new Vector3(3f * k, 2f, 0f), 0.5f, 0.125f, 1e-6f, Settings()));
            yield return SoftbodyScene.FixedSteps(1);
            var failing = new FailingSolver();
            bodies[1].Simulation.AddConstraintSolver(failing);
            var frames = new List<int>();
            foreach (var b in bodies) frames.Add(b.Simulation.Frame);
            for (int f = 0; f < 3; f++) LogAssert.Expect(LogType.Exception, "InvalidOperationException: scheduling failed");
            yield return SoftbodyScene.FixedSteps(3);
            Assert.That(bodies[1].Simulation.Frame, Is.EqualTo(frames[1]), "the failing body's frames are cancelled");
            foreach (int k in new[] { 0, 2 })
            {
                Assert.That(bodies[k].Simulation.Frame, Is.EqualTo(frames[k] + 3), $"body {k} steps beside it");
                var particles = bodies[k].Particles;
                var expected = Solver.SleepPolicy.Bounds(particles.Positions.AsReadOnly(), particles.Radii.AsReadOnly(), bodies[k].settings.ToCollisionSettings().DefaultRadius, particles.Origin);
                Assert.That(bodies[k].WorldBounds.Min, Is.EqualTo(expected.Min), $"body {k}: its component ended the step (its bounds are this step's)");
            }
            failing.Throw = false;
            yield return SoftbodyScene.FixedSteps(1);
            Assert.That(bodies[1].Simulation.Frame, Is.EqualTo(frames[1] + 1), "and steps again once it can");
        }

        [UnityTest]
        public IEnumerator SleepingBodiesAreLeftOutOfTheSchedule()
        {
            var bodies = new List<Softbody>();
            for (int k = 0; k < 4; k++) bodies.Add(m_Scene.Cube(new Vector3(3f * k, 2f, 0f), 0.5f, 0.125f, 1e-6f, Settings(sleeping: true)));
            yield return SoftbodyScene.FixedSteps(1);
            bodies[1].Sleep();
            bodies[3].Sleep();
            int frame = bodies[1].Simulation.Frame;
            yield return SoftbodyScene.FixedSteps(5);
            Assert.That(SoftbodyWorld.LastSteppedBodies, Is.EqualTo(2), "only the two awake ones");
            Assert.That(bodies[1].Simulation.Frame, Is.EqualTo(frame), "a sleeping body is not stepped");
            Assert.That(bodies[1].IsSleeping && bodies[3].IsSleeping, Is.True);
        }

        /// <summary>The smallest distance between a particle of <paramref name="a"/> and one of <paramref name="b"/> (world).</summary>
        static float Closest(Softbody a, Softbody b)
        {
            float best = float.PositiveInfinity;
            for (int i = 0; i < a.ParticleCount; i++)
                for (int j = 0; j < b.ParticleCount; j++) best = Mathf.Min(best, Vector3.Distance(a.GetPosition(i), b.GetPosition(j)));
            return best;
        }

        /// <summary>
        /// Without gravity, two 0.5 m jelly cubes 0.7 m apart fly at each other at 1 m/s each (an impulse m v on every
        /// particle). Through the world their particles never come closer than two radii (0.14 m, less what one
        /// iteration leaves); with the world off the two systems do not see each other and the cubes pass through each
        /// other (particles come within a few centimetres).
        /// </summary>
        IEnumerator CubesCollideHeadOn(bool world)
        {
            SoftbodyWorld.Enabled = world;
            Physics.gravity = Vector3.zero; // SoftbodyScene restores it
            var left = m_Scene.Cube(new Vector3(-0.6f, 1f, 0f), 0.5f, 0.125f, 1e-6f, Settings());
            var right = m_Scene.Cube(new Vector3(0.6f, 1f, 0f), 0.5f, 0.125f, 1e-6f, Settings());
            yield return SoftbodyScene.FixedSteps(1);
            foreach (var (body, v) in new[] { (left, 1f), (right, -1f) })
                for (int i = 0; i < body.ParticleCount; i++) body.AddImpulse(i, new Vector3(v * body.Particles.Masses[i], 0f, 0f));
            float closest = float.PositiveInfinity;
            bool touched = false;
            for (int step = 0; step < 50; step++) // 1 s: they meet after about 0.28 s
            {
                yield return SoftbodyScene.FixedSteps(1);
                closest = Mathf.Min(closest, Closest(left, right));
                touched |= SoftbodyWorld.LastBodyPairs == 1 && SoftbodyWorld.LastContactPairs > 0;
            }
            if (world)
            {
                Assert.That(touched, Is.True, "the cubes were in contact in the world");
                Assert.That(closest, Is.GreaterThan(0.14f - 0.02f), "never closer than two particle radii");
            }
            else Assert.That(closest, Is.LessThan(0.07f), "without the world they pass through each other");
        }

        [UnityTest] public IEnumerator TwoCubesInDifferentSystemsCollide() => CubesCollideHeadOn(true);
        [UnityTest] public IEnumerator WithTheWorldOffTwoCubesPassThroughEachOther() => CubesCollideHeadOn(false);
    }
}
