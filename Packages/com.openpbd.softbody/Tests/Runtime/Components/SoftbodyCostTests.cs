using System.Collections;
using NUnit.Framework;
using OpenPbd.Collision;
using OpenPbd.Components;
using OpenPbd.IO;
using OpenPbd.UnityScene;
using UnityEngine;
using UnityEngine.TestTools;

namespace OpenPbd.Tests.Components
{
    /// <summary>
    /// PlayMode: no cost for what a scene does not use. Each test counts the passes run (collision frames, plasticity
    /// passes, bone updates, solvers present); none times anything.
    /// </summary>
    public class SoftbodyCostTests
    {
        SoftbodyScene m_Scene;

        [SetUp] public void SetUp() => m_Scene = new SoftbodyScene();
        [TearDown] public void TearDown() => m_Scene.Dispose();

        static SoftbodySettings Awake()
        {
            var s = SoftbodySettings.Default;
            s.particleRadius = 0.03f;
            s.sleeping = false; // these tests count an awake body's work
            return s;
        }

        [UnityTest]
        public IEnumerator NoCollisionPassRunsWhileNoColliderIsInRange()
        {
            for (int k = 0; k < 100; k++) // a hundred boxes 20 m and more away
            {
                var go = m_Scene.Track(new GameObject("far box"));
                go.transform.position = new Vector3(20f + 2f * (k % 10), 2f * (k / 10), 0f);
                go.AddComponent<BoxCollider>();
            }
            m_Scene.Ground(Vector3.zero, 4f);
            var body = m_Scene.Cube(new Vector3(0f, 3f, 0f), 0.5f, 0.125f, 1e-6f, Awake());
            yield return SoftbodyScene.FixedSteps(20); // 0.4 s: it fell 0.8 m, still 1.9 m above the ground
            Assert.That(body.Simulation.Frame, Is.EqualTo(20));
            Assert.That(body.SceneColliders.CollisionFrames, Is.EqualTo(0), "no collision pass: nothing in range");
            Assert.That(body.SceneColliders.Solver, Is.Null);
            yield return SoftbodyScene.FixedSteps(40); // it lands
            Assert.That(body.SceneColliders.CollisionFrames, Is.GreaterThan(0));
            yield return SoftbodyScene.FixedSteps(150); // and settles on the ground
            Assert.That(body.SceneColliders.Colliders.Count, Is.EqualTo(1), "the ground only, never the far boxes");
            int frames = body.SceneColliders.CollisionFrames;
            yield return SoftbodyScene.FixedSteps(10);
            Assert.That(body.SceneColliders.CollisionFrames, Is.EqualTo(frames + 10), "one pass a frame while resting on it");
        }

        /// <summary>A 20 kg weight on a beam from a fixed hook; <paramref name="strength"/> is the beam's beamStrength, or none.</summary>
        static string Hook(string strength) => @"{ ""hook"": { ""slotType"": ""main"",
            ""nodes"": [ [""id"", ""posX"", ""posY"", ""posZ""], [""hook"", 0, 0, 2, {""fixed"": true}], {""nodeWeight"": 20}, [""weight"", 0, 0, 1] ],
            ""beams"": [ [""id1:"", ""id2:""], {""beamSpring"": 1000000, ""beamDamp"": 0" + strength + @"}, [""hook"", ""weight""] ] } }";

        [UnityTest]
        public IEnumerator NoPlasticityPassRunsWhenNoStickCanYield()
        {
            var s = Awake();
            const string json = "{ \"format\": \"openpbd-softbody\", \"version\": 1, \"defaults\": { \"mass\": 1, \"compliance\": 1e-6 }, " +
                "\"particles\": [ {\"id\": \"a\", \"position\": [0, 2, 0], \"fixed\": true}, {\"id\": \"b\", \"position\": [0, 1, 0]} ], " +
                "\"sticks\": [ {\"a\": \"a\", \"b\": \"b\"} ] }";
            var plain = m_Scene.Body(json, BodyFormat.Json, Vector3.zero, s);
            var deformable = m_Scene.Body(Hook(""), BodyFormat.JBeam, new Vector3(-5f, 0f, 0f), s);
            var weak = m_Scene.Body(Hook(@", ""beamStrength"": 150"), BodyFormat.JBeam, new Vector3(5f, 0f, 0f), s);
            yield return SoftbodyScene.FixedSteps(50); // the 196 N weight breaks the 150 N beam at once
            Assert.That(plain.Simulation.PlasticityPasses, Is.EqualTo(0), "a JSON stick without limits cannot yield: no pass");
            Assert.That(deformable.Simulation.PlasticityPasses, Is.EqualTo(50 * deformable.settings.substeps), "a JBeam beam yields at its default beamDeform (220 kN): one pass a substep");
            Assert.That(weak.Particles.Sticks[0].Kind, Is.EqualTo(OpenPbd.Dynamics.StickKind.Broken));
            int passes = weak.Simulation.PlasticityPasses;
            Assert.That(passes, Is.GreaterThan(0), "the breakable beam was checked until it broke");
            yield return SoftbodyScene.FixedSteps(10);
            Assert.That(weak.Simulation.PlasticityPasses, Is.EqualTo(passes), "once broken, nothing is left to yield");
        }

        [UnityTest]
        public IEnumerator NoSelfCollisionSolverExistsUnlessSelfCollisionIsOn()
        {
            var body = m_Scene.Cube(new Vector3(0f, 3f, 0f), 0.5f, 0.125f, 1e-6f, Awake());
            Assert.That(body.Simulation.GetConstraintSolver<ParticleCollisionSolver>(), Is.Null, "off: no grid, no pass");
            body.settings.selfCollision = true;
            yield return SoftbodyScene.FixedSteps(1);
            Assert.That(body.Simulation.GetConstraintSolver<ParticleCollisionSolver>(), Is.Not.Null);
            body.settings.selfCollision = false;
            yield return SoftbodyScene.FixedSteps(1);
            Assert.That(body.Simulation.GetConstraintSolver<ParticleCollisionSolver>(), Is.Null, "and turned off again, removed");
        }

        [UnityTest]
        public IEnumerator AnUnseenSkinMovesNoBonesButItsBoundsFollowTheBody()
        {
            var body = m_Scene.Cube(new Vector3(0f, 3f, 0f), 0.5f, 0.125f, 1e-6f, Awake());
            var skin = body.gameObject.AddComponent<Skin>();
            skin.mesh = m_Scene.Track(SoftbodyScene.CubeMesh(0.5f));
            var renderer = body.GetComponent<SkinnedMeshRenderer>();
            renderer.enabled = false; // no camera can see a disabled renderer, in the Editor's Scene view neither
            yield return null;
            Assert.That(skin.IsBound, Is.True);
            yield return SoftbodyScene.FixedSteps(10);
            Assert.That(renderer.isVisible, Is.False);
            Assert.That(skin.HandleUpdates, Is.EqualTo(0), "no bone moved while unseen");
            Assert.That(skin.BoundsOnlyUpdates, Is.GreaterThan(0));
            // The bounds still follow the falling body, so Unity culls it where it is, not where it was bound.
            float lowest = float.PositiveInfinity; // in the particles' frame, the bounds' space (the handles' root at Origin)
            foreach (var p in body.LocalPositions) lowest = Mathf.Min(lowest, p.y);
            Assert.That(lowest, Is.LessThan(2.7f), "it fell");
            Assert.That(renderer.localBounds.min.y, Is.LessThanOrEqualTo(lowest + 1e-4f), "the bounds reach the lowest particle");
            skin.updateWhenInvisible = true;
            int boundsOnly = skin.BoundsOnlyUpdates;
            yield return null; // this frame's LateUpdate
            yield return null;
            Assert.That(skin.HandleUpdates, Is.GreaterThan(0), "moved again when asked to");
            Assert.That(skin.BoundsOnlyUpdates, Is.EqualTo(boundsOnly));
        }
    }
}
