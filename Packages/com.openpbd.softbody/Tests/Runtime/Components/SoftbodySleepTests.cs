using System.Collections;
using System.Collections.Generic;
using NUnit.Framework;
using OpenPbd.Components;
using OpenPbd.IO;
using OpenPbd.Solver;
using Unity.Mathematics;
using UnityEngine;
using UnityEngine.TestTools;

namespace OpenPbd.Tests.Components
{
    /// <summary>
    /// PlayMode: sleeping through the player loop. A body at rest falls asleep, is not stepped (its simulation's frame count
    /// stops: no job is scheduled for it) and keeps its state bit for bit; each trigger of issue 15 wakes it, and the body
    /// is stepped again on the next fixed step. Work is counted (frames stepped, steps slept), never timed.
    /// </summary>
    public class SoftbodySleepTests
    {
        SoftbodyScene m_Scene;

        [SetUp] public void SetUp() => m_Scene = new SoftbodyScene();
        [TearDown] public void TearDown() => m_Scene.Dispose();

        static SoftbodySettings Settings(bool sleeping = true) => SoftbodyScene.SleepTestSettings(sleeping);

        /// <summary>A 0.5 m jelly cube (64 particles) dropped 5 cm onto a ground box at y = 0.</summary>
        Softbody RestingCube(Vector3 at, SoftbodySettings settings)
        {
            m_Scene.Ground(new Vector3(at.x, 0f, at.z));
            return m_Scene.Cube(at + new Vector3(0f, 0.3f, 0f), 0.5f, 0.125f, 1e-6f, settings);
        }

        /// <summary>Steps until <paramref name="body"/> sleeps (at most 10 s of simulated time), failing otherwise.</summary>
        static IEnumerator UntilAsleep(Softbody body)
        {
            for (int i = 0; i < 500 && !body.IsSleeping; i++) yield return new WaitForFixedUpdate();
            Assert.That(body.IsSleeping, Is.True, "the body came to rest and fell asleep");
        }

        /// <summary>Asserts that one fixed step after a trigger the body is awake, woken by <paramref name="reason"/>, and was stepped.</summary>
        static IEnumerator AssertWakes(Softbody body, WakeReason reason)
        {
            int frame = body.Simulation.Frame;
            yield return new WaitForFixedUpdate();
            Assert.That(body.IsSleeping, Is.False, "woken");
            Assert.That(body.LastWakeReason, Is.EqualTo(reason));
            Assert.That(body.Simulation.Frame, Is.EqualTo(frame + 1), "and stepped at the next fixed step");
        }

        [UnityTest]
        public IEnumerator ABodyAtRestFallsAsleepSchedulesNothingAndKeepsItsStateBitForBit()
        {
            var body = RestingCube(Vector3.zero, Settings());
            int fellAsleep = 0;
            body.FellAsleep += b => fellAsleep++;
            yield return UntilAsleep(body);
            Assert.That(fellAsleep, Is.EqualTo(1));
            Assert.That(body.LastWakeReason, Is.EqualTo(WakeReason.None), "it never woke");
            Assert.That(SoftbodyScene.Lowest(body), Is.EqualTo(0.03f).Within(0.005f), "asleep where it rests, a radius above the ground");
            for (int i = 0; i < body.ParticleCount; i++)
                Assert.That(body.GetVelocity(i).magnitude, Is.LessThan(body.settings.sleepSpeed), $"particle {i} slower than the threshold");
            int frame = body.Simulation.Frame, slept = body.SleptSteps;
            float3[] positions = body.LocalPositions.ToArray(), velocities = body.Velocities.ToArray();
            double3 origin = body.Origin;
            yield return SoftbodyScene.FixedSteps(100);
            Assert.That(body.IsSleeping, Is.True);
            Assert.That(body.Simulation.Frame, Is.EqualTo(frame), "no step: no job scheduled for 100 fixed steps");
            Assert.That(body.SleptSteps, Is.EqualTo(slept + 100), "each of them skipped");
            Assert.That(body.LocalPositions.ToArray(), Is.EqualTo(positions), "positions bit for bit");
            Assert.That(body.Velocities.ToArray(), Is.EqualTo(velocities), "velocities bit for bit");
            Assert.That(body.Origin, Is.EqualTo(origin));
        }

        [UnityTest]
        public IEnumerator WithSleepingOffABodyAtRestIsSteppedEveryFixedStep()
        {
            var body = RestingCube(Vector3.zero, Settings(sleeping: false));
            yield return SoftbodyScene.FixedSteps(300); // 6 s: the body with sleeping on is asleep well before (the test above)
            Assert.That(body.IsSleeping, Is.False);
            Assert.That(body.Simulation.Frame, Is.EqualTo(300));
            Assert.That(body.SleptSteps, Is.EqualTo(0));
            body.Sleep();
            Assert.That(body.IsSleeping, Is.False, "Sleep() is ignored with sleeping off");
        }

        [UnityTest]
        public IEnumerator TurningSleepingOffWakesASleepingBody()
        {
            var body = RestingCube(Vector3.zero, Settings());
            yield return UntilAsleep(body);
            body.settings.sleeping = false;
            yield return AssertWakes(body, WakeReason.Settings);
            yield return SoftbodyScene.FixedSteps(100);
            Assert.That(body.IsSleeping, Is.False, "and it stays awake");
        }

        // ---- the triggers, one test each ----

        /// <summary>Moves its kinematic Rigidbody at a constant velocity with MovePosition, every fixed step.</summary>
        public sealed class KinematicMover : MonoBehaviour
        {
            public Vector3 Velocity;
            void FixedUpdate()
            {
                var rb = GetComponent<Rigidbody>();
                rb.MovePosition(rb.position + Velocity * Time.fixedDeltaTime);
            }
        }

        [UnityTest]
        public IEnumerator AMovingColliderComingNearWakesItBeforeItTouches()
        {
            var body = RestingCube(Vector3.zero, Settings());
            yield return UntilAsleep(body);
            var pusher = m_Scene.Track(new GameObject("pusher"));
            pusher.transform.position = new Vector3(-2f, 0.25f, 0f);
            pusher.AddComponent<BoxCollider>().size = new Vector3(0.4f, 0.4f, 1f);
            var rb = pusher.AddComponent<Rigidbody>();
            rb.isKinematic = true;
            pusher.AddComponent<KinematicMover>().Velocity = new Vector3(1f, 0f, 0f);
            float faceAtWake = float.NaN;
            WakeReason reason = WakeReason.None;
            body.WokeUp += (b, r) => { reason = r; faceAtWake = pusher.transform.position.x + 0.2f; };
            for (int i = 0; i < 150 && body.IsSleeping; i++) yield return new WaitForFixedUpdate(); // 2 cm a step
            Assert.That(reason, Is.EqualTo(WakeReason.Contact));
            Assert.That(faceAtWake, Is.LessThan((float)body.WorldBounds.Min.x), "woken while the pusher's face was still short of the body");
            Assert.That(faceAtWake, Is.GreaterThan(-1.8f), "not at once: only once it came into range");
            yield return SoftbodyScene.FixedSteps(60);
            Assert.That(SoftbodyScene.Centroid(body).x, Is.GreaterThan(0.2f), "and, awake, it is pushed along");
        }

        [UnityTest]
        public IEnumerator AStaticColliderThatStaysPutLetsItSleepAndTeleportingItWakesIt()
        {
            var body = RestingCube(Vector3.zero, Settings());
            var wall = m_Scene.Track(new GameObject("wall"));
            wall.transform.position = new Vector3(0.36f, 0.5f, 0f); // its face 4 cm from the particles' surface: in range, not touching
            wall.AddComponent<BoxCollider>().size = new Vector3(0.2f, 1f, 1f);
            yield return UntilAsleep(body);
            yield return SoftbodyScene.FixedSteps(50);
            Assert.That(body.IsSleeping, Is.True, "ground and wall in range, neither moves");
            Assert.That(body.SceneColliders.Colliders.Count, Is.EqualTo(2), "both in range");
            wall.transform.position += new Vector3(-0.01f, 0f, 0f); // a user teleports the static wall 1 cm closer
            yield return AssertWakes(body, WakeReason.Contact);
        }

        [UnityTest]
        public IEnumerator AnAwakeBodyComingNearWakesIt()
        {
            var sleeper = RestingCube(Vector3.zero, Settings());
            yield return UntilAsleep(sleeper);
            var faller = m_Scene.Cube(new Vector3(0f, 3f, 0f), 0.5f, 0.125f, 1e-6f, Settings());
            double gapAtWake = double.NaN, reach = double.NaN;
            sleeper.WokeUp += (b, r) =>
            {
                gapAtWake = faller.WorldBounds.Min.y - b.WorldBounds.Max.y;
                reach = SleepSettings.Default.ContactMargin + OpenPbd.Solver.SleepPolicy.MaxSpeed(faller.Velocities) * SoftbodyScene.Step;
            };
            for (int i = 0; i < 60 && sleeper.IsSleeping; i++) yield return new WaitForFixedUpdate();
            Assert.That(sleeper.IsSleeping, Is.False);
            Assert.That(sleeper.LastWakeReason, Is.EqualTo(WakeReason.Contact));
            Assert.That(gapAtWake, Is.LessThanOrEqualTo(reach), "when the awake body came within reach: the margin plus its fastest particle's speed times dt");
            Assert.That(gapAtWake, Is.GreaterThan(0.0), "before the falling body got there, so the sleeper pushes back at the contact");
        }

        [UnityTest]
        public IEnumerator ASleepingBodyDoesNotWakeSleepersAndWokenOrReEnabledItDoes()
        {
            var sleeper = RestingCube(Vector3.zero, Settings());
            yield return UntilAsleep(sleeper);
            var other = m_Scene.Cube(new Vector3(0f, 1.5f, 0f), 0.5f, 0.125f, 1e-6f, Settings());
            yield return new WaitForFixedUpdate();
            Assert.That(sleeper.IsSleeping, Is.True, "1.5 m up, slow: out of reach");
            other.enabled = false;
            other.enabled = true; // rebuilt where its transform is, awake
            yield return new WaitForFixedUpdate();
            other.Sleep();
            yield return SoftbodyScene.FixedSteps(5);
            Assert.That(sleeper.IsSleeping, Is.True, "re-enabled and put to sleep again: still nothing");
            // Thrown down at 20 m/s and put to sleep after one step, the other body hangs where, awake, its speed would put
            // it within the sleeper's reach (the margin plus its speed times dt): asleep, it must wake nothing.
            for (int i = 0; i < other.ParticleCount; i++) other.AddImpulse(i, other.Particles.Masses[i] * new Vector3(0f, -20f, 0f));
            yield return new WaitForFixedUpdate();
            other.Sleep();
            double gap = other.WorldBounds.Min.y - sleeper.WorldBounds.Max.y;
            float reach = SleepSettings.Default.ContactMargin + OpenPbd.Solver.SleepPolicy.MaxSpeed(other.Velocities) * SoftbodyScene.Step;
            Assert.That(sleeper.IsSleeping, Is.True, "it was slow when the sleeper last looked");
            Assert.That(gap, Is.GreaterThan(0.0).And.LessThan(reach), "now within reach, were it awake");
            yield return SoftbodyScene.FixedSteps(20);
            Assert.That(sleeper.IsSleeping, Is.True, "a sleeping body within reach wakes nothing");
            other.WakeUp();
            double gapAtWake = double.NaN;
            sleeper.WokeUp += (b, r) => gapAtWake = other.WorldBounds.Min.y - b.WorldBounds.Max.y;
            yield return new WaitForFixedUpdate();
            Assert.That(sleeper.IsSleeping, Is.False, "woken, it is within reach at once: the sleeper wakes at the next step");
            Assert.That(sleeper.LastWakeReason, Is.EqualTo(WakeReason.Contact));
            Assert.That(gapAtWake, Is.GreaterThan(0.0), "before it got there");
        }

        [UnityTest]
        public IEnumerator ABodyThrownAndPutToSleepAtOnceSeesWhatItIsThrownAt()
        {
            var body = RestingCube(Vector3.zero, Settings());
            yield return UntilAsleep(body);
            var wall = m_Scene.Track(new GameObject("wall"));
            wall.transform.position = new Vector3(0.7f, 0.5f, 0f); // 45 cm from the body's side: out of range at rest
            wall.AddComponent<BoxCollider>().size = new Vector3(0.2f, 1f, 1f);
            yield return SoftbodyScene.FixedSteps(5);
            Assert.That(body.IsSleeping, Is.True, "the wall is out of the resting body's range");
            for (int i = 0; i < body.ParticleCount; i++) body.AddImpulse(i, body.Particles.Masses[i] * new Vector3(30f, 0f, 0f));
            body.Sleep(); // thrown at 30 m/s toward the wall, asleep before any step: its swept bounds now reach 60 cm further
            yield return AssertWakes(body, WakeReason.Contact);
        }

        [UnityTest]
        public IEnumerator AForceWakesIt()
        {
            var body = RestingCube(Vector3.zero, Settings());
            yield return UntilAsleep(body);
            body.AddForce(0, new Vector3(0f, 10f, 0f));
            Assert.That(body.IsSleeping, Is.False, "at once");
            yield return AssertWakes(body, WakeReason.Force);
        }

        [UnityTest]
        public IEnumerator AnImpulseWakesItAndMovesIt()
        {
            var body = RestingCube(Vector3.zero, Settings());
            yield return UntilAsleep(body);
            float before = SoftbodyScene.Centroid(body).y;
            for (int i = 0; i < body.ParticleCount; i++) body.AddImpulse(i, body.Particles.Masses[i] * new Vector3(0f, 1f, 0f)); // 1 m/s up
            yield return AssertWakes(body, WakeReason.Force);
            yield return SoftbodyScene.FixedSteps(4);
            Assert.That(SoftbodyScene.Centroid(body).y - before, Is.GreaterThan(0.05f), "thrown up at 1 m/s: about 8 cm in 0.1 s");
        }

        [UnityTest]
        public IEnumerator AMovedPinOrAnchorWakesIt()
        {
            var body = RestingCube(Vector3.zero, Settings());
            yield return UntilAsleep(body);
            int top = 0;
            for (int i = 0; i < body.ParticleCount; i++) if (body.GetPosition(i).y > body.GetPosition(top).y) top = i;
            body.Pin(top);
            yield return AssertWakes(body, WakeReason.Pin);
            yield return UntilAsleep(body);
            Vector3 anchor = body.GetPosition(top) + new Vector3(0f, 0.01f, 0f);
            body.MoveAnchor(top, anchor);
            yield return AssertWakes(body, WakeReason.Pin);
            Assert.That(body.GetPosition(top).y, Is.EqualTo(anchor.y).Within(1e-5f), "the pinned particle followed its anchor up");
            yield return UntilAsleep(body);
            int spring = body.AddSpring(0, body.GetPosition(0), 1e-4f, 1f);
            yield return AssertWakes(body, WakeReason.Pin);
            yield return UntilAsleep(body);
            body.MoveSpring(spring, body.GetPosition(0) + new Vector3(0.1f, 0f, 0f));
            yield return AssertWakes(body, WakeReason.Pin);
        }

        [UnityTest]
        public IEnumerator AChangeToStiffnessGravityScaleOrMassWakesIt()
        {
            var body = RestingCube(Vector3.zero, Settings());
            float mass = body.Particles.Masses[0];
            var changes = new System.Action[]
            {
                () => { body.settings.model = SoftbodyStickModel.Pbd; },
                () => { body.settings.stiffness = 0.5f; },
                () => { body.settings.gravityScale = 0.5f; },
                () => { body.settings.massScale = 2f; },
            };
            foreach (var change in changes)
            {
                yield return UntilAsleep(body);
                change();
                yield return AssertWakes(body, WakeReason.Settings);
            }
            Assert.That(body.Particles.Masses[0], Is.EqualTo(2f * mass).Within(1e-6f), "the new mass was applied");
        }

        [UnityTest]
        public IEnumerator AChangeToPhysicsGravityWakesIt()
        {
            var body = RestingCube(Vector3.zero, Settings());
            yield return UntilAsleep(body);
            Physics.gravity = new Vector3(0f, 9.81f, 0f); // upside down: it must leave the ground
            yield return AssertWakes(body, WakeReason.Gravity);
            yield return SoftbodyScene.FixedSteps(20);
            Assert.That(SoftbodyScene.Lowest(body), Is.GreaterThan(0.5f), "it falls up");
        }

        [UnityTest]
        public IEnumerator MovingItsTransformWakesIt()
        {
            var body = RestingCube(Vector3.zero, Settings());
            yield return UntilAsleep(body);
            yield return SoftbodyScene.FixedSteps(10);
            Assert.That(body.IsSleeping, Is.True);
            body.transform.position += new Vector3(0f, 0f, 0.001f);
            yield return AssertWakes(body, WakeReason.Transform);
            yield return UntilAsleep(body);
            body.transform.rotation = Quaternion.Euler(0f, 10f, 0f);
            yield return AssertWakes(body, WakeReason.Transform);
        }

        /// <summary>A 20 kg weight hanging on a 0.6 m beam from a fixed hook; the beam holds 1 kN (the weight weighs 196 N, twice that when it is first loaded).</summary>
        const string StrongHook = @"{ ""hook"": { ""slotType"": ""main"",
            ""nodes"": [ [""id"", ""posX"", ""posY"", ""posZ""], [""hook"", 0, 0, 1, {""fixed"": true}], {""nodeWeight"": 20}, [""weight"", 0, 0, 0.4] ],
            ""beams"": [ [""id1:"", ""id2:""], {""beamSpring"": 1000000, ""beamDamp"": 0, ""beamStrength"": 1000}, [""hook"", ""weight""] ] } }";

        IEnumerator BreakAHookBeside(Softbody sleeper, Vector3 at, List<WakeReason> reasons)
        {
            var s = Settings(sleeping: false);
            s.particleRadius = 0f;
            var hook = m_Scene.Body(StrongHook, BodyFormat.JBeam, at, s);
            int broke = 0;
            hook.StickBroken += (b, stick) => broke++;
            sleeper.WokeUp += (b, r) => reasons.Add(r);
            yield return SoftbodyScene.FixedSteps(20);
            Assert.That(broke, Is.EqualTo(0), "the beam holds the weight");
            Assert.That(sleeper.IsSleeping, Is.True, "an awake body this far away does not wake it");
            int weight = hook.Particles.Pins[0].Particle == 0 ? 1 : 0;
            hook.AddForce(weight, new Vector3(0f, -5000f, 0f));
            yield return new WaitForFixedUpdate();
            Assert.That(broke, Is.EqualTo(1), "5 kN more breaks it");
        }

        [UnityTest]
        public IEnumerator AStickBreakingNearbyWakesIt()
        {
            var sleeper = RestingCube(Vector3.zero, Settings());
            yield return UntilAsleep(sleeper);
            var reasons = new List<WakeReason>();
            yield return BreakAHookBeside(sleeper, new Vector3(0.7f, 0.3f, 0f), reasons); // the beam's midpoint 0.6 m from the cube
            Assert.That(reasons, Is.EqualTo(new[] { WakeReason.StickBroken }));
            Assert.That(sleeper.IsSleeping, Is.False);
        }

        [UnityTest]
        public IEnumerator AStickBreakingFarAwayLetsItSleep()
        {
            var sleeper = RestingCube(Vector3.zero, Settings());
            yield return UntilAsleep(sleeper);
            var reasons = new List<WakeReason>();
            yield return BreakAHookBeside(sleeper, new Vector3(3f, 0.3f, 0f), reasons); // 2.7 m away: beyond the 1 m break distance
            yield return SoftbodyScene.FixedSteps(5);
            Assert.That(reasons, Is.Empty);
            Assert.That(sleeper.IsSleeping, Is.True);
        }

        [UnityTest]
        public IEnumerator WakeUpAndSleepFromCode()
        {
            var body = RestingCube(Vector3.zero, Settings());
            yield return UntilAsleep(body);
            body.WakeUp();
            Assert.That(body.IsSleeping, Is.False);
            Assert.That(body.LastWakeReason, Is.EqualTo(WakeReason.Requested));
            body.Sleep();
            Assert.That(body.IsSleeping, Is.True);
            int frame = body.Simulation.Frame;
            yield return SoftbodyScene.FixedSteps(5);
            Assert.That(body.Simulation.Frame, Is.EqualTo(frame));
        }

        [UnityTest]
        public IEnumerator ManySleepingBodiesCostOnlyTheirChecks()
        {
            var bodies = new List<Softbody>();
            for (int k = 0; k < 10; k++) bodies.Add(RestingCube(new Vector3(3f * k, 0f, 0f), Settings(sleeping: k != 0)));
            foreach (var b in bodies) if (b.settings.sleeping) yield return UntilAsleep(b);
            var frames = new int[bodies.Count];
            for (int k = 0; k < bodies.Count; k++) frames[k] = bodies[k].Simulation.Frame;
            yield return SoftbodyScene.FixedSteps(50);
            int stepped = 0;
            for (int k = 0; k < bodies.Count; k++) stepped += bodies[k].Simulation.Frame - frames[k];
            Assert.That(stepped, Is.EqualTo(50), "of 10 bodies only the one with sleeping off was stepped, 3 m from the others");
        }
    }
}
