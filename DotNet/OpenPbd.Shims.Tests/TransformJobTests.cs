using System;
using System.Collections.Generic;
using System.Threading;
using NUnit.Framework;
using Unity.Collections;
using Unity.Collections.LowLevel.Unsafe;
using Unity.Jobs;
using Unity.Jobs.LowLevel.Unsafe;
using UnityEngine;
using UnityEngine.Jobs;
using UnityEngine.TestTools.Harness;

namespace OpenPbd.Shims.Tests
{
    /// <summary>
    /// TransformAccessArray and IJobParallelForTransform as Unity 2022.3 has them: writes land at the Transform of their
    /// index, batches of whole hierarchies run in parallel, read-only scheduling, the container's safety handle (leaks,
    /// use after Dispose), per-index container restriction, the transform fences, and no managed allocation per schedule.
    /// </summary>
    public class TransformJobTests
    {
        readonly List<GameObject> m_Objects = new List<GameObject>();

        [TearDown]
        public void DestroyObjects()
        {
            foreach (var go in m_Objects) UnityEngine.Object.DestroyImmediate(go);
            m_Objects.Clear();
        }

        /// <summary><paramref name="roots"/> roots each with <paramref name="children"/> children, the children interleaved by root.</summary>
        Transform[] Forest(int roots, int children, out Transform[] rootTransforms)
        {
            rootTransforms = new Transform[roots];
            var all = new Transform[roots * children];
            for (int r = 0; r < roots; r++)
            {
                var root = new GameObject($"root {r}");
                m_Objects.Add(root);
                root.transform.position = new Vector3(10f * r, 0f, 0f);
                rootTransforms[r] = root.transform;
            }
            for (int c = 0; c < children; c++)
                for (int r = 0; r < roots; r++)
                {
                    var child = new GameObject($"child {r}.{c}").transform;
                    child.SetParent(rootTransforms[r], false);
                    all[c * roots + r] = child;
                }
            return all;
        }

        struct PlaceByIndex : IJobParallelForTransform
        {
            public NativeArray<int> Threads;
            public int SleepMs;

            public void Execute(int index, TransformAccess transform)
            {
                transform.localPosition = new Vector3(index, 0f, 0f);
                transform.localScale = new Vector3(index + 1f, 1f, 1f);
                Threads[index] = Thread.CurrentThread.ManagedThreadId;
                if (SleepMs > 0) Thread.Sleep(SleepMs);
            }
        }

        [Test]
        public void WritesLandOnTheTransformOfTheirIndex()
        {
            Transform[] bones = Forest(3, 5, out _);
            var transforms = new TransformAccessArray(bones);
            using var threads = new NativeArray<int>(bones.Length, Allocator.TempJob);
            new PlaceByIndex { Threads = threads }.Schedule(transforms).Complete();
            for (int i = 0; i < bones.Length; i++)
            {
                Assert.That(bones[i].localPosition, Is.EqualTo(new Vector3(i, 0f, 0f)), $"bone {i}");
                Assert.That(bones[i].localScale.x, Is.EqualTo(i + 1f));
                Assert.That(threads[i], Is.Not.EqualTo(0), "every index ran once");
            }
            Assert.That(transforms[4], Is.SameAs(bones[4]));
            transforms.Dispose();
        }

        [Test]
        public void BatchesOfWholeHierarchiesRunInParallel()
        {
            Assume.That(JobsUtility.JobWorkerCount, Is.GreaterThan(0), "needs a worker thread");
            Transform[] bones = Forest(8, 4, out Transform[] roots);
            var transforms = new TransformAccessArray(bones, 8);
            using var threads = new NativeArray<int>(bones.Length, Allocator.TempJob);
            new PlaceByIndex { Threads = threads, SleepMs = 2 }.Schedule(transforms).Complete();
            var byRoot = new Dictionary<Transform, int>();
            var distinct = new HashSet<int>();
            for (int i = 0; i < bones.Length; i++)
            {
                distinct.Add(threads[i]);
                Transform root = bones[i].parent;
                if (byRoot.TryGetValue(root, out int thread)) Assert.That(threads[i], Is.EqualTo(thread), $"{root.gameObject.name}'s Transforms on one thread");
                else byRoot[root] = threads[i];
            }
            Assert.That(distinct.Count, Is.GreaterThan(1), "the hierarchies' batches ran on several threads");
            transforms.Dispose();
        }

        struct WorldPose : IJobParallelForTransform
        {
            public void Execute(int index, TransformAccess transform)
            {
                transform.SetPositionAndRotation(new Vector3(1f, 2f, 3f + index), Quaternion.Euler(0f, 90f, 0f));
            }
        }

        [Test]
        public void WorldPoseGoesThroughTheParent()
        {
            var parent = new GameObject("parent").transform;
            m_Objects.Add(parent.gameObject);
            parent.position = new Vector3(5f, 0f, 0f);
            parent.rotation = Quaternion.Euler(0f, 45f, 0f);
            parent.localScale = new Vector3(2f, 2f, 2f);
            var child = new GameObject("child").transform;
            child.SetParent(parent, false);
            var transforms = new TransformAccessArray(new[] { child });
            new WorldPose().Schedule(transforms).Complete();
            Assert.That(Vector3.Distance(child.position, new Vector3(1f, 2f, 3f)), Is.LessThan(1e-5f));
            Assert.That(Quaternion.Angle(child.rotation, Quaternion.Euler(0f, 90f, 0f)), Is.LessThan(1e-3f));
            Assert.That(Quaternion.Angle(child.localRotation, Quaternion.Euler(0f, 45f, 0f)), Is.LessThan(1e-3f));
            transforms.Dispose();
        }

        struct RecordsValidity : IJobParallelForTransform
        {
            public NativeArray<int> Seen;

            public void Execute(int index, TransformAccess transform)
            {
                Seen[index] = transform.isValid ? 1 : 2;
                if (transform.isValid) Seen[index] += 10 * (int)transform.localToWorldMatrix.m03;
            }
        }

        [Test]
        public void ScheduleSkipsInvalidTransformsAndReadOnlyPassesThemAsInvalid()
        {
            Transform[] bones = Forest(2, 1, out _);
            var destroyed = new GameObject("destroyed").transform;
            UnityEngine.Object.DestroyImmediate(destroyed.gameObject);
            var transforms = new TransformAccessArray(new[] { bones[0], null, destroyed, bones[1] });
            using var seen = new NativeArray<int>(4, Allocator.TempJob);
            new RecordsValidity { Seen = seen }.Schedule(transforms).Complete();
            Assert.That(seen.ToArray(), Is.EqualTo(new[] { 1, 0, 0, 101 }), "read-write: invalid entries never reach Execute");
            new RecordsValidity { Seen = seen }.ScheduleReadOnly(transforms, 1).Complete();
            Assert.That(seen.ToArray(), Is.EqualTo(new[] { 1, 2, 2, 101 }), "read-only: every entry, the invalid ones with isValid false");
            transforms.Dispose();
        }

        struct WritesInReadOnly : IJobParallelForTransform
        {
            public void Execute(int index, TransformAccess transform) => transform.localPosition = Vector3.one;
        }

        struct ReadsInvalid : IJobParallelForTransform
        {
            public void Execute(int index, TransformAccess transform) { var _ = transform.position; }
        }

        [Test]
        public void AReadOnlyJobCannotWriteAndAnInvalidTransformAccessCannotBeRead()
        {
            Transform[] bones = Forest(1, 2, out _);
            var transforms = new TransformAccessArray(bones);
            var e = Assert.Throws<InvalidOperationException>(() => new WritesInReadOnly().RunReadOnly(transforms));
            Assert.That(e.Message, Is.EqualTo("Cannot write to TransformAccess since the transform job was scheduled as read-only"));
            Assert.That(bones[0].localPosition, Is.EqualTo(Vector3.zero));
            transforms.Add(null);
            var n = Assert.Throws<NullReferenceException>(() => new ReadsInvalid().RunReadOnly(transforms));
            Assert.That(n.Message, Is.EqualTo("The TransformAccess is not valid and points to an invalid hierarchy"));
            transforms.Dispose();
        }

        struct WritesNextIndex : IJobParallelForTransform
        {
            public NativeArray<int> Values;
            public void Execute(int index, TransformAccess transform) => Values[(index + 1) % Values.Length] = index;
        }

        [Test]
        public void EachExecuteMayTouchRestrictedContainersOnlyAtItsIndex()
        {
            Transform[] bones = Forest(1, 3, out _);
            var transforms = new TransformAccessArray(bones);
            using var values = new NativeArray<int>(3, Allocator.TempJob);
            var e = Assert.Throws<IndexOutOfRangeException>(() => new WritesNextIndex { Values = values }.RunReadOnly(transforms));
            StringAssert.StartsWith("Index 1 is out of restricted IJobParallelFor range [0...0] in ReadWriteBuffer.", e.Message);
            transforms.Dispose();
        }

        [Test]
        public void TheArrayIsAListOfTransforms()
        {
            Transform[] bones = Forest(1, 3, out _);
            var transforms = new TransformAccessArray(2);
            Assert.That(transforms.isCreated, Is.True);
            Assert.That(transforms.length, Is.EqualTo(0));
            Assert.That(transforms.capacity, Is.EqualTo(2));
            foreach (var b in bones) transforms.Add(b);
            Assert.That(transforms.length, Is.EqualTo(3));
            Assert.That(transforms.capacity, Is.GreaterThanOrEqualTo(3));
            transforms.RemoveAtSwapBack(0);
            Assert.That(transforms.length, Is.EqualTo(2));
            Assert.That(transforms[0], Is.SameAs(bones[2]));
            transforms[1] = bones[0];
            Assert.That(transforms[1], Is.SameAs(bones[0]));
            Assert.Throws<IndexOutOfRangeException>(() => { var _ = transforms[2]; });
            transforms.SetTransforms(bones);
            Assert.That(transforms.length, Is.EqualTo(3));
            Assert.That(transforms[0], Is.SameAs(bones[0]));
            transforms.Dispose();
        }

        [Test]
        public void UseAfterDisposeThrowsObjectDisposedException()
        {
            Transform[] bones = Forest(1, 2, out _);
            var transforms = new TransformAccessArray(bones);
            var copy = transforms;
            transforms.Dispose();
            Assert.That(transforms.isCreated, Is.False);
            Assert.That(copy.isCreated, Is.True, "as in Unity, a copy keeps its pointer");
            var e = Assert.Throws<ObjectDisposedException>(() => { var _ = copy.length; });
            StringAssert.Contains("The UnityEngine.Jobs.TransformAccessArray has been deallocated, it is not allowed to access it", e.Message);
            Assert.Throws<ObjectDisposedException>(() => { var _ = copy[0]; });
            Assert.Throws<ObjectDisposedException>(() => copy.Add(bones[0]));
            Assert.Throws<ObjectDisposedException>(() => copy.RemoveAtSwapBack(0));
            Assert.Throws<ObjectDisposedException>(() => new WorldPose().Schedule(copy));
            Assert.Throws<ObjectDisposedException>(() => copy.Dispose(), "disposing twice");
            Assert.Throws<ObjectDisposedException>(() => default(TransformAccessArray).Dispose(), "an array never created has no handle");
            Assert.Throws<ObjectDisposedException>(() => new WorldPose().Schedule(default(TransformAccessArray)));
        }

        [Test]
        public void AnUndisposedTransformAccessArrayFailsTheTestAsALeak()
        {
            Transform[] bones = Forest(1, 1, out _);
            var scope = new PlayerLoopScopeAttribute();
            scope.BeforeTest(null);
            var leaked = new TransformAccessArray(bones);
            var e = Assert.Throws<AssertionException>(() => scope.AfterTest(null));
            StringAssert.Contains("A Native Collection has not been disposed, resulting in a memory leak", e.Message);
            StringAssert.Contains("UnityEngine.Jobs.TransformAccessArray", e.Message);
            leaked.Dispose();
            scope.BeforeTest(null);
            new TransformAccessArray(bones).Dispose();
            Assert.DoesNotThrow(() => scope.AfterTest(null));
        }

        [Test]
        public void TheArrayStaysUsableOnTheMainThreadWhileItsJobIsPending()
        {
            // Unity hands the array's safety handle to no job: only Dispose marks it invalid.
            Transform[] bones = Forest(1, 2, out _);
            var transforms = new TransformAccessArray(bones);
            using var threads = new NativeArray<int>(bones.Length, Allocator.TempJob);
            JobHandle h = new PlaceByIndex { Threads = threads }.Schedule(transforms);
            Assert.That(transforms.length, Is.EqualTo(2));
            Assert.That(transforms[1], Is.SameAs(bones[1]));
            h.Complete();
            transforms.Dispose();
        }

        struct ShiftX : IJobParallelForTransform
        {
            public NativeArray<float> Seen;
            public float X;
            public int SleepMs;

            public void Execute(int index, TransformAccess transform)
            {
                if (SleepMs > 0) Thread.Sleep(SleepMs);
                Seen[index] = transform.localPosition.x;
                transform.localPosition = new Vector3(X, 0f, 0f);
            }
        }

        [Test, Timeout(30000)] // a Complete that cannot run what it waits for hangs: fail instead
        public void TwoJobsWritingOneHierarchyRunInKickOrderAndCompletingTheSecondRunsTheFirst([Values(0, 1)] int workers)
        {
            // No dependency between them (two arrays over one hierarchy): the hierarchy's fence orders them.
            int saved = JobsUtility.JobWorkerCount;
            JobsUtility.JobWorkerCount = Math.Min(workers, JobsUtility.JobWorkerMaximumCount);
            try
            {
                Transform[] bones = Forest(1, 2, out _);
                var first = new TransformAccessArray(bones);
                var second = new TransformAccessArray(new[] { bones[1], bones[0] });
                using var seenFirst = new NativeArray<float>(2, Allocator.TempJob);
                using var seenSecond = new NativeArray<float>(2, Allocator.TempJob);
                JobHandle a = new ShiftX { Seen = seenFirst, X = 1f, SleepMs = 20 }.Schedule(first);
                JobHandle.ScheduleBatchedJobs();
                JobHandle b = new ShiftX { Seen = seenSecond, X = 2f }.Schedule(second);
                b.Complete(); // with no worker, only this Complete can run a: it waits for it through the fence
                Assert.That(seenSecond.ToArray(), Is.EqualTo(new[] { 1f, 1f }), "the second job saw the first one's writes");
                Assert.That(a.IsCompleted, Is.True);
                a.Complete();
                Assert.That(seenFirst.ToArray(), Is.EqualTo(new[] { 0f, 0f }));
                Assert.That(bones[0].localPosition.x, Is.EqualTo(2f));
                first.Dispose();
                second.Dispose();
            }
            finally { JobsUtility.JobWorkerCount = saved; }
        }

        [Test]
        public void MainThreadAccessToAFencedHierarchyCompletesItsJobs()
        {
            // No worker: only the main thread runs the jobs, when an access waits for them (IsCompleted kicks the batch).
            int workers = JobsUtility.JobWorkerCount;
            JobsUtility.JobWorkerCount = 0;
            try
            {
                Transform[] bones = Forest(2, 2, out Transform[] roots);
                var other = new GameObject("other").transform;
                m_Objects.Add(other.gameObject);
                var transforms = new TransformAccessArray(new[] { bones[0], bones[2] }); // both under root 0
                using var threads = new NativeArray<int>(4, Allocator.TempJob);
                JobHandle h = new PlaceByIndex { Threads = threads }.Schedule(transforms);
                other.position = Vector3.one;
                Assert.That(bones[1].localPosition, Is.EqualTo(Vector3.zero), "root 1's hierarchy is not fenced");
                Assert.That(h.IsCompleted, Is.False);
                Assert.That(roots[0].position, Is.EqualTo(new Vector3(0f, 0f, 0f)), "reading root 0 waits for the job...");
                Assert.That(h.IsCompleted, Is.True);
                Assert.That(bones[2].localPosition, Is.EqualTo(new Vector3(1f, 0f, 0f)), "...so the main thread sees its writes");
                Assert.That(threads[0], Is.Not.EqualTo(0), "and the job's containers are the main thread's again");
                Assert.That(Transform.s_Fences, Is.EqualTo(0), "no fence left");
                h.Complete();

                JobHandle readOnly = new RecordsValidity { Seen = threads }.ScheduleReadOnly(transforms, 1);
                Assert.That(bones[2].position, Is.EqualTo(new Vector3(1f, 0f, 0f)));
                Assert.That(readOnly.IsCompleted, Is.False, "reading does not wait for a read-only job");
                bones[0].localScale = Vector3.one;
                Assert.That(readOnly.IsCompleted, Is.True, "writing does");
                readOnly.Complete();
                transforms.Dispose();
            }
            finally { JobsUtility.JobWorkerCount = workers; }
        }

        [Test]
        public void SchedulingAllocatesNoManagedMemoryOnceWarm()
        {
            Transform[] bones = Forest(4, 16, out _);
            var transforms = new TransformAccessArray(bones);
            using var threads = new NativeArray<int>(bones.Length, Allocator.Persistent);
            void Frame()
            {
                JobHandle h = new PlaceByIndex { Threads = threads }.Schedule(transforms);
                h = new RecordsValidity { Seen = threads }.ScheduleReadOnly(transforms, 8, h);
                h.Complete();
            }
            for (int i = 0; i < 100; i++) Frame();
            long before = GC.GetAllocatedBytesForCurrentThread();
            const int frames = 1000, jobsPerFrame = 2;
            for (int i = 0; i < frames; i++) Frame();
            Assert.That(GC.GetAllocatedBytesForCurrentThread() - before, Is.LessThan(frames * jobsPerFrame));
            transforms.Dispose();
        }
    }
}
