using System.Linq;
using NUnit.Framework;
using UnityEngine;
using UnityEngine.TestTools;

namespace OpenPbd.Shims.Tests
{
    /// <summary>
    /// MonoBehaviour lifecycle against the Unity manual's "Order of execution for event functions" and the scripting
    /// reference of Awake, OnEnable, Start, OnDisable, OnDestroy, Object.Destroy, AddComponent, DisallowMultipleComponent,
    /// RequireComponent, Behaviour.enabled and GameObject.SetActive.
    /// </summary>
    public class LifecycleTests : PlayerLoopFixture
    {
        [Test]
        public void AddComponentRunsAwakeThenOnEnableAtOnce()
        {
            Make("a").AddComponent<Recorder>();
            Assert.That(Recorder.Log, Is.EqualTo(new[] { "a.Awake", "a.OnEnable" }));
        }

        [Test]
        public void AComponentsNameIsItsGameObjectsBothWays()
        {
            var go = Make("a");
            var r = go.AddComponent<Recorder>();
            var t = go.transform;
            go.name = "b";
            Assert.That(r.name, Is.EqualTo("b"), "the GameObject renamed");
            Assert.That(t.name, Is.EqualTo("b"));
            r.name = "c";
            Assert.That(go.name, Is.EqualTo("c"), "a component renamed renames its GameObject");
            Assert.That(t.name, Is.EqualTo("c"), "and every component on it");
        }

        [Test]
        public void StartRunsOnceBeforeTheFirstUpdate()
        {
            var r = Make("a").AddComponent<Recorder>();
            Frames(3);
            Assert.That(Recorder.Log.Count(m => m == "a.Start"), Is.EqualTo(1));
            Assert.That(Recorder.Log.IndexOf("a.Start"), Is.LessThan(Recorder.Log.IndexOf("a.Update")));
            Assert.That(r.Updates, Is.EqualTo(3));
            Assert.That(r.LateUpdates, Is.EqualTo(3));
        }

        [Test]
        public void AFrameRunsFixedUpdateThenUpdateThenLateUpdate()
        {
            Time.captureDeltaTime = 0.05f; // at least two fixed steps of 0.02 s in each frame
            Make("a").AddComponent<Recorder>();
            Recorder.Log.Clear();
            Frames(1);
            var log = Recorder.Log;
            Assert.That(log[0], Is.EqualTo("a.Start"));
            int lastFixed = log.LastIndexOf("a.FixedUpdate"), update = log.IndexOf("a.Update"), late = log.IndexOf("a.LateUpdate");
            Assert.That(log.IndexOf("a.FixedUpdate"), Is.GreaterThan(0));
            Assert.That(lastFixed, Is.LessThan(update));
            Assert.That(update, Is.LessThan(late));
        }

        [Test]
        public void AwakeRunsForADisabledScriptButOnEnableAndStartWaitForEnabled()
        {
            var go = Make("a", active: false);
            var r = go.AddComponent<Recorder>();
            r.enabled = false;
            go.SetActive(true);
            Frames(2);
            Assert.That(Recorder.Log, Is.EqualTo(new[] { "a.Awake" }));
            r.enabled = true;
            Assert.That(Recorder.Log.Last(), Is.EqualTo("a.OnEnable"));
            Frames(1);
            Assert.That(Recorder.Log.Skip(2).ToArray(), Is.EqualTo(new[] { "a.Start", "a.FixedUpdate", "a.Update", "a.LateUpdate" }).Or.EqualTo(new[] { "a.Start", "a.Update", "a.LateUpdate" }));
        }

        [Test]
        public void AnInactiveGameObjectDefersAwakeUntilActivated()
        {
            var go = Make("a", active: false);
            var r = go.AddComponent<Recorder>();
            Frames(2);
            Assert.That(Recorder.Log, Is.Empty, "no message while inactive");
            Assert.That(r.isActiveAndEnabled, Is.False);
            go.SetActive(true);
            Assert.That(Recorder.Log, Is.EqualTo(new[] { "a.Awake", "a.OnEnable" }));
        }

        [Test]
        public void SetActiveAndEnabledSendOnDisableAndOnEnableToChildren()
        {
            var parent = Make("p");
            var child = Make("c");
            child.transform.SetParent(parent.transform);
            var r = child.AddComponent<Recorder>();
            Recorder.Log.Clear();
            parent.SetActive(false);
            Assert.That(child.activeSelf, Is.True);
            Assert.That(child.activeInHierarchy, Is.False);
            Assert.That(Recorder.Log, Is.EqualTo(new[] { "c.OnDisable" }));
            Frames(1);
            Assert.That(r.Updates, Is.EqualTo(0), "no Update while inactive in the hierarchy");
            parent.SetActive(true);
            r.enabled = false;
            r.enabled = true;
            Assert.That(Recorder.Log, Is.EqualTo(new[] { "c.OnDisable", "c.OnEnable", "c.OnDisable", "c.OnEnable" }));
        }

        [Test]
        public void OnDisableAlreadySeesTheGameObjectInactive()
        {
            var go = Make("a");
            var probe = go.AddComponent<DisableProbe>();
            go.SetActive(false);
            Assert.That(probe.ActiveInHierarchyInOnDisable, Is.False);
            Assert.That(probe.IsActiveAndEnabledInOnDisable, Is.False);
        }

        [Test]
        public void DestroyingAHierarchyDisablesEverythingFirstThenDestroysTopDown()
        {
            var parent = Make("p");
            var child = new GameObject("c");
            child.transform.SetParent(parent.transform);
            parent.AddComponent<Recorder>();
            child.AddComponent<Recorder>();
            Recorder.Log.Clear();
            Object.DestroyImmediate(parent);
            Assert.That(Recorder.Log, Is.EqualTo(new[] { "p.OnDisable", "c.OnDisable", "p.OnDestroy", "c.OnDestroy" }));
            Assert.That(child == null, Is.True);
        }

        [Test]
        public void AScriptsExceptionIsLoggedAndTheFrameGoesOn()
        {
            Make("t").AddComponent<Thrower>();
            var r = Make("a").AddComponent<Recorder>();
            LogAssert.Expect(LogType.Exception, "InvalidOperationException: broken script");
            Frames(1);
            Assert.That(r.Updates, Is.EqualTo(1));
            Assert.That(r.LateUpdates, Is.EqualTo(1));
        }

        [Test]
        public void ATransformCannotBeDestroyedOnItsOwn()
        {
            var go = Make("a");
            LogAssert.Expect(LogType.Error, "Can't destroy Transform component of 'a'. If you want to destroy the game object, please call 'Destroy' on the game object instead. Destroying the transform component is not allowed.");
            Object.DestroyImmediate(go.transform);
            Assert.That(go.transform != null, Is.True);
        }

        [Test]
        public void DestroyIsDeferredToTheEndOfTheFrameAndDestroyImmediateIsNot()
        {
            var go = Make("a");
            var r = go.AddComponent<Recorder>();
            Object.Destroy(go);
            Assert.That(go != null, Is.True, "still alive until the end of the frame");
            Frames(1);
            Assert.That(go == null, Is.True);
            Assert.That(r == null, Is.True);
            var log = Recorder.Log;
            Assert.That(log.IndexOf("a.OnDisable"), Is.GreaterThan(log.IndexOf("a.LateUpdate")));
            Assert.That(log.Last(), Is.EqualTo("a.OnDestroy"));

            var b = Make("b");
            b.AddComponent<Recorder>();
            Object.DestroyImmediate(b);
            Assert.That(b == null, Is.True);
            Assert.That(Recorder.Log.Skip(Recorder.Log.Count - 2), Is.EqualTo(new[] { "b.OnDisable", "b.OnDestroy" }));
        }

        [Test]
        public void DestroyingAComponentRemovesItFromItsGameObject()
        {
            var go = Make("a");
            var r = go.AddComponent<Recorder>();
            Object.Destroy(r);
            Frames(1);
            Assert.That(go.GetComponent<Recorder>() == null, Is.True);
            Assert.That(go != null, Is.True);
        }

        [Test]
        public void OnDestroyIsNotSentToAScriptThatWasNeverActive()
        {
            var go = Make("a", active: false);
            go.AddComponent<Recorder>();
            Object.DestroyImmediate(go);
            Assert.That(Recorder.Log, Is.Empty);
        }

        [Test]
        public void DestroyInEditModeIsRefusedWithUnitysError()
        {
            UnityEngine.Harness.PlayerLoop.ExitPlayMode();
            var go = Make("a");
            LogAssert.Expect(LogType.Error, "Destroy may not be called from edit mode! Use DestroyImmediate instead.\nDestroying an object in edit mode destroys it permanently.");
            Object.Destroy(go);
            UnityEngine.Harness.PlayerLoop.DestroyQueued(true);
            Assert.That(go != null, Is.True);
        }

        [Test]
        public void DisallowMultipleComponentRefusesASecondOneAndItsSubclasses()
        {
            var go = Make("a");
            Assert.That(go.AddComponent<Single>(), Is.Not.Null);
            LogAssert.Expect(LogType.Error, "Can't add 'DerivedSingle' to a because a 'Single' is already added to the game object!\nA GameObject can only contain one 'Single' component.");
            Assert.That(go.AddComponent<DerivedSingle>() == null, Is.True);
            LogAssert.Expect(LogType.Error, "Can't add 'Single' to a because a 'Single' is already added to the game object!\nA GameObject can only contain one 'Single' component.");
            Assert.That(go.AddComponent<Single>() == null, Is.True);
            Assert.That(go.GetComponents<Single>().Length, Is.EqualTo(1));
        }

        [Test]
        public void AGameObjectHoldsOneRenderer()
        {
            var go = Make("cube");
            go.AddComponent<MeshRenderer>();
            LogAssert.Expect(LogType.Error, "Can't add component 'SkinnedMeshRenderer' to cube because it conflicts with the existing 'MeshRenderer' derived component!");
            Assert.That(go.AddComponent<SkinnedMeshRenderer>() == null, Is.True);
        }

        [Test]
        public void RequireComponentAddsTheRequiredScriptFirst()
        {
            var go = Make("a");
            go.AddComponent<NeedsRecorder>();
            Assert.That(go.GetComponent<Recorder>(), Is.Not.Null);
            Assert.That(Recorder.Log, Is.EqualTo(new[] { "a.Awake", "a.OnEnable" }));
        }

        [Test]
        public void EditModeSendsMessagesOnlyToExecuteAlwaysScripts()
        {
            UnityEngine.Harness.PlayerLoop.ExitPlayMode();
            var go = Make("a");
            go.AddComponent<Recorder>();
            go.AddComponent<EditModeRecorder>();
            Frames(2);
            Object.DestroyImmediate(go);
            Assert.That(Recorder.Log, Is.EqualTo(new[] { "a.Awake", "a.OnEnable", "a.OnDisable", "a.OnDestroy" }),
                "the [ExecuteAlways] one only, and no Update outside play mode");
        }
    }
}
