using System;
using System.Collections;
using System.Collections.Generic;
using System.Text.RegularExpressions;
using NUnit.Framework;
using OpenPbd.Components;
using OpenPbd.IO;
using Unity.Collections;
using Unity.Mathematics;
using UnityEngine;
using UnityEngine.TestTools;

namespace OpenPbd.Tests.Components
{
    /// <summary>
    /// PlayMode: the Softbody component on the player loop, with the scene's colliders and Rigidbodies. Fixed 20 ms frames
    /// (captureDeltaTime) unless a test says otherwise; every expected value comes from the physics of the scene.
    /// </summary>
    public class SoftbodyTests
    {
        SoftbodyScene m_Scene;

        [SetUp] public void SetUp() => m_Scene = new SoftbodyScene();
        [TearDown] public void TearDown() => m_Scene.Dispose();

        static SoftbodySettings Settings(float radius = 0.05f, int substeps = 20)
        {
            var s = SoftbodySettings.Default;
            s.particleRadius = radius;
            s.substeps = substeps;
            return s;
        }

        [UnityTest]
        public IEnumerator AJellyCubeFallsOntoAGroundBoxAndRestsOnItsParticleRadius()
        {
            m_Scene.Ground(Vector3.zero);
            // A 1 m cube at 0.25 m spacing: 4 x 4 x 4 particles at +-0.125 and +-0.375 m from the centre, stiff sticks.
            var body = m_Scene.Cube(new Vector3(0f, 1f, 0f), 1f, 0.25f, 1e-7f, Settings());
            Assert.That(body.ParticleCount, Is.EqualTo(64));
            yield return SoftbodyScene.FixedSteps(150);
            // At rest on the box's top (y = 0): the bottom layer touches at its radius, the centroid 1.5 spacings above it.
            Assert.That(SoftbodyScene.Lowest(body), Is.EqualTo(0.05f).Within(0.005f));
            Assert.That(SoftbodyScene.Centroid(body).y, Is.EqualTo(0.05f + 0.375f).Within(0.005f));
            for (int i = 0; i < body.ParticleCount; i++) Assert.That(body.GetVelocity(i).magnitude, Is.LessThan(0.05f), $"particle {i} at rest");
        }

        [UnityTest]
        public IEnumerator ABodyReachingTheSpeedLimitIsWarnedOnceAndASlowerOneNot()
        {
            var capped = Settings();
            capped.maxSpeed = 1f; // free fall reaches it after 1 / 9.81 = 0.10 s
            var body = m_Scene.Cube(new Vector3(0f, 10f, 0f), 1f, 0.25f, 1e-7f, capped);
            body.gameObject.name = "capped";
            m_Scene.Cube(new Vector3(5f, 10f, 0f), 1f, 0.25f, 1e-7f, Settings()); // 500 m/s: 0.4 s of fall gives 3.9 m/s
            var warnings = new List<string>();
            Application.LogCallback log = (message, stack, type) => { if (type == LogType.Warning && message.Contains("maxSpeed")) warnings.Add(message); };
            Application.logMessageReceived += log;
            try
            {
                yield return SoftbodyScene.FixedSteps(4); // 0.08 s: below the limit
                Assert.That(warnings, Is.Empty);
                yield return SoftbodyScene.FixedSteps(16); // 0.4 s
                Assert.That(warnings.Count, Is.EqualTo(1), string.Join("\n", warnings));
                StringAssert.Contains("Softbody 'capped': particles reached maxSpeed (1 m/s)", warnings[0]);
                var raised = body.settings;
                raised.maxSpeed = 2f; // the advice followed: a new limit, said again when reached (0.2 s later)
                body.settings = raised;
                yield return SoftbodyScene.FixedSteps(20);
            }
            finally { Application.logMessageReceived -= log; }
            Assert.That(warnings.Count, Is.EqualTo(2), string.Join("\n", warnings));
            StringAssert.Contains("Softbody 'capped': particles reached maxSpeed (2 m/s)", warnings[1]);
        }

        /// <summary>A 5 x 5 cloth of 0.25 m cells, its two far corners fixed (the clothesline sample's material), in JSON.</summary>
        static string Clothesline()
        {
            var particles = new List<string>();
            var sticks = new List<string>();
            for (int i = 0; i < 5; i++)
                for (int j = 0; j < 5; j++)
                {
                    bool corner = j == 0 && (i == 0 || i == 4);
                    particles.Add($"{{\"id\": \"p{i}{j}\", \"position\": [{0.25f * i - 0.5f}, 2, {0.25f * j}]{(corner ? ", \"fixed\": true" : "")}}}");
                    if (i < 4) sticks.Add($"{{\"a\": \"p{i}{j}\", \"b\": \"p{i + 1}{j}\"}}");
                    if (j < 4) sticks.Add($"{{\"a\": \"p{i}{j}\", \"b\": \"p{i}{j + 1}\"}}");
                }
            return "{ \"format\": \"openpbd-softbody\", \"version\": 1, \"defaults\": { \"mass\": 0.01, \"compliance\": 1e-6, \"damping\": 0.05 }, " +
                   "\"particles\": [" + string.Join(", ", particles) + "], \"sticks\": [" + string.Join(", ", sticks) + "] }";
        }

        [UnityTest]
        public IEnumerator TheClotheslinesPinnedCornersStayAtTheirAnchorsWhileItSags()
        {
            var body = m_Scene.Body(Clothesline(), BodyFormat.Json, new Vector3(3f, 0f, 0f), SoftbodySettings.Default);
            var pins = body.Particles.Pins;
            Assert.That(pins.Length, Is.EqualTo(2));
            var anchors = new[] { body.GetPosition(pins[0].Particle), body.GetPosition(pins[1].Particle) };
            Assert.That(anchors[0], Is.EqualTo(new Vector3(2.5f, 2f, 0f)), "the file's (-0.5, 2, 0) placed at x + 3");
            float lowest = SoftbodyScene.Lowest(body);
            for (int i = 0; i < 100; i++)
            {
                yield return new WaitForFixedUpdate();
                lowest = Mathf.Min(lowest, SoftbodyScene.Lowest(body));
                Assert.That(body.GetPosition(body.Particles.Pins[0].Particle), Is.EqualTo(anchors[0]));
                Assert.That(body.GetPosition(body.Particles.Pins[1].Particle), Is.EqualTo(anchors[1]));
            }
            // The 1 m cloth swings down about its fixed edge like a pendulum: its free edge passes 1 m below the anchors.
            Assert.That(lowest, Is.LessThan(2f - 0.95f));
        }

        const string WeakHook = @"{ ""weak"": { ""slotType"": ""main"",
            ""nodes"": [ [""id"", ""posX"", ""posY"", ""posZ""], [""hook"", 0, 0, 2, {""fixed"": true}], {""nodeWeight"": 20}, [""weight"", 0, 0, 1] ],
            ""beams"": [ [""id1:"", ""id2:""], {""beamSpring"": 1000000, ""beamDamp"": 0, ""beamStrength"": 150}, [""hook"", ""weight""] ] } }";

        [UnityTest]
        public IEnumerator AWeakStickBreaksUnderItsLoadAndTheEventFiresOnce()
        {
            var body = m_Scene.Body(WeakHook, BodyFormat.JBeam, Vector3.zero, Settings(0f));
            var broken = new List<int>();
            body.StickBroken += (b, stick) => { Assert.That(b, Is.SameAs(body)); broken.Add(stick); };
            yield return SoftbodyScene.FixedSteps(50); // 20 kg weighs 196 N > the 150 N strength
            Assert.That(broken, Is.EqualTo(new[] { 0 }));
            int weight = body.Particles.Pins[0].Particle == 0 ? 1 : 0;
            Assert.That(body.GetPosition(weight).y, Is.LessThan(0.5f), "the weight falls once the stick broke");
        }

        [UnityTest]
        public IEnumerator ABodyTenKilometresAwayMatchesTheSameBodyAtTheOrigin()
        {
            var far = new Vector3(10000.3f, 0f, -9999.7f); // not on the frame grid, nor exact in float
            m_Scene.Ground(Vector3.zero);
            m_Scene.Ground(far);
            var nearBody = m_Scene.Cube(new Vector3(0f, 0.6f, 0f), 1f, 0.25f, 1e-6f, Settings());
            var farBody = m_Scene.Cube(far + new Vector3(0f, 0.6f, 0f), 1f, 0.25f, 1e-6f, Settings());
            yield return SoftbodyScene.FixedSteps(60);
            for (int i = 0; i < nearBody.ParticleCount; i++)
                Assert.That((farBody.GetPosition(i) - far - nearBody.GetPosition(i)).magnitude, Is.LessThan(2e-3f),
                    "within the float resolution of Unity's own world positions there (ulp(10 000) = 1 mm)");
            float3 d = farBody.LocalPositions[0] - nearBody.LocalPositions[0];
            Assert.That(math.length(d), Is.LessThan(1e-4f), "and the local states agree to 0.1 mm, as the manual promises");
        }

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
        public IEnumerator AKinematicBoxMovedByMovePositionPushesTheBody()
        {
            m_Scene.Ground(Vector3.zero);
            var body = m_Scene.Cube(new Vector3(0f, 0.45f, 0f), 0.5f, 0.125f, 1e-6f, Settings(0.03f));
            yield return SoftbodyScene.FixedSteps(30);
            float startX = SoftbodyScene.Centroid(body).x;
            var pusher = m_Scene.Track(new GameObject("pusher"));
            pusher.transform.position = new Vector3(-0.7f, 0.3f, 0f);
            pusher.AddComponent<BoxCollider>().size = new Vector3(0.4f, 0.4f, 1f);
            var rb = pusher.AddComponent<Rigidbody>();
            rb.isKinematic = true;
            pusher.AddComponent<KinematicMover>().Velocity = new Vector3(1f, 0f, 0f);
            yield return SoftbodyScene.FixedSteps(50); // the pusher's face travels from x = -0.5 to +0.5 m
            float face = pusher.transform.position.x + 0.2f;
            Assert.That(face, Is.GreaterThan(0.4f));
            Assert.That(SoftbodyScene.Centroid(body).x - startX, Is.GreaterThan(0.3f), "the body was pushed along");
            for (int i = 0; i < body.ParticleCount; i++)
                Assert.That(body.GetPosition(i).x, Is.GreaterThan(face + 0.03f - 0.005f), $"particle {i} stays a radius (3 cm) in front of the pusher");
        }

        [UnityTest]
        public IEnumerator WithTwoWayCouplingABodyPushesADynamicRigidbodyBack()
        {
            Rigidbody Plate(Vector3 at)
            {
                var go = m_Scene.Track(new GameObject("plate"));
                go.transform.position = at;
                go.AddComponent<BoxCollider>().size = new Vector3(2f, 0.1f, 2f);
                var rb = go.AddComponent<Rigidbody>();
                rb.mass = 10f;
                rb.useGravity = false;
                return rb;
            }
            var coupled = Plate(new Vector3(0f, 0f, 0f));
            var uncoupled = Plate(new Vector3(10f, 0f, 0f));
            var s = Settings(0.03f);
            s.twoWayCoupling = true;
            m_Scene.Cube(new Vector3(0f, 0.4f, 0f), 0.5f, 0.125f, 1e-6f, s);
            s.twoWayCoupling = false;
            m_Scene.Cube(new Vector3(10f, 0.4f, 0f), 0.5f, 0.125f, 1e-6f, s);
            yield return SoftbodyScene.FixedSteps(40);
            Assert.That(coupled.velocity.y, Is.LessThan(-0.01f), "the landing body pushed the plate down");
            Assert.That(uncoupled.velocity.y, Is.EqualTo(0f), "without coupling nothing pushes it");
        }

        [UnityTest]
        public IEnumerator ChangingPhysicsGravityAtRuntimeChangesTheFall()
        {
            var body = m_Scene.Cube(new Vector3(0f, 100f, 0f), 0.5f, 0.25f, 1e-6f, Settings(0f));
            yield return SoftbodyScene.FixedSteps(5);
            float Height() => SoftbodyScene.Centroid(body).y; // velocities below are its differences
            Physics.gravity = Vector3.zero;
            yield return SoftbodyScene.FixedSteps(2);
            float y0 = Height();
            yield return SoftbodyScene.FixedSteps(10);
            float y1 = Height();
            yield return SoftbodyScene.FixedSteps(10);
            float y2 = Height();
            Assert.That(y2 - y1, Is.EqualTo(y1 - y0).Within(1e-4f), "no gravity: the centroid keeps its velocity");
            Physics.gravity = new Vector3(0f, -20f, 0f);
            yield return SoftbodyScene.FixedSteps(10);
            float y3 = Height();
            yield return SoftbodyScene.FixedSteps(10);
            float y4 = Height();
            // Over 0.2 s windows, constant acceleration a: the second difference of displacement is a T^2 = -20 x 0.04.
            Assert.That((y4 - y3) - (y3 - y2), Is.EqualTo(-20f * 0.2f * 0.2f).Within(0.02f));
        }

        [UnityTest]
        public IEnumerator JitteredFramesInFixedUpdateModeGiveTheStateOfFixedFrames()
        {
            Time.captureDeltaTime = 0f; // the harness's jittered 5-40 ms frames (real Unity's own in batch mode)
            m_Scene.Ground(Vector3.zero);
            var awake = Settings(0.03f);
            awake.sleeping = false; // counts steps: a body at rest must not fall asleep before the 100th
            var jittered = m_Scene.Cube(new Vector3(0f, 0.6f, 0f), 0.5f, 0.125f, 1e-6f, awake);
            while (jittered.Simulation.Frame < 100) yield return new WaitForFixedUpdate(); // resumes after every fixed step
            var a = Snapshot(jittered, 100);
            UnityEngine.Object.DestroyImmediate(jittered.gameObject);
            Time.captureDeltaTime = SoftbodyScene.Step; // one fixed step per frame
            var fixedFrames = m_Scene.Cube(new Vector3(0f, 0.6f, 0f), 0.5f, 0.125f, 1e-6f, awake);
            while (fixedFrames.Simulation.Frame < 100) yield return new WaitForFixedUpdate();
            var b = Snapshot(fixedFrames, 100);
            // The fixed steps are the same 20 ms ones whatever the frames: the same state, bit for bit.
            Assert.That(a, Is.EqualTo(b));
        }

        /// <summary>The local positions after exactly <paramref name="frames"/> steps.</summary>
        static float3[] Snapshot(Softbody body, int frames)
        {
            Assert.That(body.Simulation.Frame, Is.EqualTo(frames), "stopped at the step count");
            return body.LocalPositions.ToArray();
        }

        [Test]
        public void DisablingTheComponentFreesItsNativeStateAndEnablingRebuildsIt()
        {
            var body = m_Scene.Cube(new Vector3(0f, 1f, 0f), 0.5f, 0.25f, 1e-6f, Settings());
            NativeArray<float3> positions = body.Particles.Positions;
            var sticks = body.Particles.Sticks;
            body.enabled = false;
            Assert.That(body.IsBuilt, Is.False);
            Assert.That(body.Particles, Is.Null);
            Assert.Throws<ObjectDisposedException>(() => { var _ = positions[0]; });
            Assert.Throws<ObjectDisposedException>(() => { var _ = sticks[0]; });
            body.enabled = true;
            Assert.That(body.ParticleCount, Is.EqualTo(8));
        }

        [TestCase(OpenPbd.Solver.SolverMode.Sequential)]
        [TestCase(OpenPbd.Solver.SolverMode.Colored)]
        public void ASteadyStateStepAndSkinUpdateAllocateNothing(OpenPbd.Solver.SolverMode mode)
        {
            m_Scene.Ground(Vector3.zero);
            var s = Settings(0.03f);
            s.solverMode = mode;
            var body = m_Scene.Cube(new Vector3(0f, 0.3f, 0f), 0.5f, 0.125f, 1e-6f, s);
            var skin = body.gameObject.AddComponent<OpenPbd.UnityScene.Skin>();
            skin.mesh = m_Scene.Track(SoftbodyScene.CubeMesh(0.5f));
            skin.Bind(body.Particles);
            for (int i = 0; i < 60; i++) { body.Step(SoftbodyScene.Step); skin.UpdateHandles(); }
            Assert.That(body.SceneColliders.Colliders.Count, Is.EqualTo(1), "resting on the ground");
            const int steps = 60;
            long before = GC.GetAllocatedBytesForCurrentThread();
            for (int i = 0; i < steps; i++) { body.Step(SoftbodyScene.Step); skin.UpdateHandles(); }
            long bytes = GC.GetAllocatedBytesForCurrentThread() - before;
            Assert.That(bytes, Is.LessThan(steps), $"{bytes} bytes in {steps} steps: none per step");
        }

        [UnityTest]
        public IEnumerator UpdateModeStepsOncePerFrameWithTheFramesDeltaTime()
        {
            Time.captureDeltaTime = 0.03f;
            var s = Settings(0f);
            s.updateMode = SoftbodyUpdateMode.Update;
            var body = m_Scene.Cube(new Vector3(0f, 50f, 0f), 0.5f, 0.25f, 1e-6f, s);
            for (int f = 0; f < 10; f++) yield return null;
            Assert.That(body.Simulation.Frame, Is.EqualTo(10));
            Assert.That(body.Simulation.Time, Is.EqualTo(0.3).Within(1e-5));
        }

        [Test]
        public void AMissingSourceIsAnErrorNotAnException()
        {
            LogAssert.Expect(LogType.Error, new Regex("Softbody 'nothing': no Resources asset at 'OpenPbd/does-not-exist'"));
            var go = m_Scene.Track(new GameObject("nothing"));
            go.SetActive(false);
            var body = go.AddComponent<Softbody>();
            body.source = new SoftbodySource { kind = SoftbodySourceKind.Resources, resourcePath = "OpenPbd/does-not-exist" };
            go.SetActive(true);
            Assert.That(body.IsBuilt, Is.False);
            Assert.That(body.Messages.Count, Is.EqualTo(1));
            Assert.Throws<InvalidOperationException>(() => body.GetPosition(0));
        }

        [Test]
        public void OutOfRangeSettingsAreClampedAndNamed()
        {
            var s = SoftbodySettings.Default;
            s.substeps = 0;
            s.iterations = 1000;
            s.drag = float.NaN;
            s.massScale = -1f;
            var changes = new List<string>();
            Assert.That(s.Sanitize(changes), Is.True);
            Assert.That(s.substeps, Is.EqualTo(1));
            Assert.That(s.iterations, Is.EqualTo(SoftbodySettings.MaxIterations));
            Assert.That(s.drag, Is.EqualTo(0f));
            Assert.That(s.massScale, Is.EqualTo(0.0001f));
            Assert.That(changes, Is.EqualTo(new[] { "substeps: 0 -> 1", "iterations: 1000 -> 50", "drag: NaN -> 0", "massScale: -1 -> 0.0001" }));
            Assert.That(s.Sanitize(), Is.False, "a sanitized value stays");
        }

        [UnityTest]
        public IEnumerator ASourceSetAfterAddComponentBuildsWithoutAnError()
        {
            var go = m_Scene.Track(new GameObject("late"));
            go.transform.position = new Vector3(0f, 5f, 0f);
            var body = go.AddComponent<Softbody>(); // active: OnEnable finds no mesh yet, and waits
            go.AddComponent<MeshFilter>().sharedMesh = m_Scene.Track(SoftbodyScene.CubeMesh(0.5f));
            var source = body.source;
            source.latticeSpacing = 0.25f;
            body.source = source;
            yield return null; // Start builds it
            Assert.That(body.IsBuilt, Is.True);
            Assert.That(body.ParticleCount, Is.EqualTo(8));
        }

        [UnityTest]
        public IEnumerator AFailedSourceIsRetriedWhenItChanges()
        {
            LogAssert.Expect(LogType.Error, new Regex("no Resources asset at 'OpenPbd/missing'"));
            var go = m_Scene.Track(new GameObject("retry"));
            go.SetActive(false);
            var body = go.AddComponent<Softbody>();
            body.source = new SoftbodySource { kind = SoftbodySourceKind.Resources, resourcePath = "OpenPbd/missing" };
            go.SetActive(true);
            Assert.That(body.IsBuilt, Is.False);
            go.AddComponent<MeshFilter>().sharedMesh = m_Scene.Track(SoftbodyScene.CubeMesh(0.5f));
            var fixedSource = SoftbodySource.Default;
            fixedSource.latticeSpacing = 0.25f;
            body.source = fixedSource;
            yield return new WaitForFixedUpdate();
            Assert.That(body.IsBuilt, Is.True, "the next step built the changed source");
        }

        [UnityTest]
        public IEnumerator TheBodysOwnColliderIsIgnored()
        {
            var body = m_Scene.Cube(new Vector3(0f, 2f, 0f), 1f, 0.25f, 1e-6f, Settings());
            body.gameObject.AddComponent<BoxCollider>(); // a default Cube keeps its BoxCollider
            yield return SoftbodyScene.FixedSteps(50);
            Assert.That(SoftbodyScene.Centroid(body).y, Is.LessThan(2f - 0.5f * 9.81f * 0.9f * 0.9f), "it falls freely, not held by its own collider");
        }

        [Test]
        public void AMeshLatticeIsBuiltInMetresAtTheTransformsScale()
        {
            var go = m_Scene.Track(new GameObject("scaled"));
            go.SetActive(false);
            go.transform.localScale = new Vector3(2f, 2f, 2f);
            go.AddComponent<MeshFilter>().sharedMesh = m_Scene.Track(SoftbodyScene.CubeMesh(1f));
            var body = go.AddComponent<Softbody>();
            body.source = new SoftbodySource { kind = SoftbodySourceKind.MeshLattice, latticeSpacing = 0.5f, latticeDensity = 100f };
            go.SetActive(true);
            // A 2 m cube at 0.5 m: 4 x 4 x 4 particles, weighing density x volume = 100 x 8 kg, 0.5 m apart.
            Assert.That(body.ParticleCount, Is.EqualTo(64));
            double mass = 0;
            for (int i = 0; i < body.ParticleCount; i++) mass += body.Particles.Masses[i];
            Assert.That(mass, Is.EqualTo(800.0).Within(1e-3));
            Assert.That((body.GetPosition(1) - body.GetPosition(0)).magnitude, Is.EqualTo(0.5f).Within(1e-5f));
        }

        [UnityTest]
        public IEnumerator AFloatingOriginShiftMovesARestingBodyWithoutAJump()
        {
            var ground = m_Scene.Ground(Vector3.zero);
            var body = m_Scene.Cube(new Vector3(0f, 0.6f, 0f), 0.5f, 0.125f, 1e-6f, Settings(0.03f));
            yield return SoftbodyScene.FixedSteps(60);
            int held = body.GetClosestParticleTo(new Vector3(0f, 1f, 0f));
            body.AddSpring(held, body.GetPosition(held), 1e-3f, 1f);
            yield return SoftbodyScene.FixedSteps(20);
            var shift = new Vector3(-500f, 0f, 300f);
            float restingY = SoftbodyScene.Centroid(body).y;
            Vector3 before = SoftbodyScene.Centroid(body);
            ground.transform.position += shift; // the whole world moves...
            body.ShiftOrigin(shift);            // ...and the body is told
            yield return SoftbodyScene.FixedSteps(20);
            Vector3 after = SoftbodyScene.Centroid(body);
            Assert.That((after - before - shift).magnitude, Is.LessThan(1e-3f), "it moved with the world and stayed at rest");
            Assert.That(after.y, Is.EqualTo(restingY).Within(1e-3f));
        }

        [UnityTest]
        public IEnumerator ChangingAGraphSettingInPlayAppliesItWithoutMovingTheBody()
        {
            var body = m_Scene.Cube(new Vector3(0f, 10f, 0f), 0.5f, 0.25f, 1e-6f, Settings(0f));
            yield return SoftbodyScene.FixedSteps(10);
            float mass = body.Particles.Masses[0];
            Vector3 before = SoftbodyScene.Centroid(body), velocity = body.GetVelocity(0);
            var s = body.settings;
            s.massScale = 2f;
            s.complianceScale = 10f;
            body.settings = s;
            yield return SoftbodyScene.FixedSteps(1);
            Assert.That(body.Particles.Masses[0], Is.EqualTo(2f * mass));
            Assert.That(body.Particles.Sticks[0].Compliance, Is.EqualTo(1e-5f).Within(1e-9f));
            // One more 20 ms step of free fall, not a jump back to the spawn height.
            Vector3 expected = before + velocity * SoftbodyScene.Step + 0.5f * Physics.gravity * SoftbodyScene.Step * SoftbodyScene.Step;
            Assert.That((SoftbodyScene.Centroid(body) - expected).magnitude, Is.LessThan(1e-3f));
        }
    }
}
