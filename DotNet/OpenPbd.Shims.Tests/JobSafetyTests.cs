using System;
using System.Text.RegularExpressions;
using NUnit.Framework;
using Unity.Collections;
using Unity.Collections.LowLevel.Unsafe;
using Unity.Jobs;
using Unity.Jobs.LowLevel.Unsafe;
using UnityEngine;
using UnityEngine.TestTools;
using UnityEngine.TestTools.Harness;

namespace OpenPbd.Shims.Tests
{
    /// <summary>
    /// The safety system as Unity runs it with ENABLE_UNITY_COLLECTIONS_CHECKS (the Editor): Temp memory in scheduled
    /// jobs, main-thread access to a scheduled job's containers, write conflicts between jobs, [ReadOnly] / [WriteOnly],
    /// parallel-for index ranges, disposal, leaks, and scheduling without managed allocation.
    /// </summary>
    public class JobSafetyTests
    {
        struct Fill : IJob
        {
            public NativeArray<int> Values;
            public int Value;
            public void Execute() { for (int i = 0; i < Values.Length; i++) Values[i] = Value; }
        }

        struct Sum : IJob
        {
            [ReadOnly] public NativeArray<int> Values;
            public NativeArray<int> Total;
            public void Execute() { int s = 0; for (int i = 0; i < Values.Length; i++) s += Values[i]; Total[0] = s; }
        }

        struct WritesReadOnly : IJob
        {
            [ReadOnly] public NativeArray<int> Values;
            public void Execute() => Values[0] = 1;
        }

        struct ReadsWriteOnly : IJob
        {
            [WriteOnly] public NativeArray<int> Values;
            public NativeArray<int> Out;
            public void Execute() => Out[0] = Values[0];
        }

        struct WritesNeighbour : IJobParallelFor
        {
            public NativeArray<int> Values;
            public void Execute(int i) => Values[(i + 1) % Values.Length] = i;
        }

        struct WritesNeighbourFreely : IJobParallelFor
        {
            [NativeDisableParallelForRestriction] public NativeArray<int> Values;
            public void Execute(int i) { if (i % 2 == 0) Values[i + 1] = i; }
        }

        struct Nested { public NativeArray<int> Inner; }

        struct HoldsNested : IJob
        {
            public Nested Data;
            public void Execute() => Data.Inner[0] = 7;
        }

        [Test]
        public void SchedulingAJobOnTempMemoryThrowsUnitysMessageButRunAllowsIt()
        {
            var temp = new NativeArray<int>(4, Allocator.Temp);
            var e = Assert.Throws<InvalidOperationException>(() => new Fill { Values = temp, Value = 1 }.Schedule());
            Assert.That(e.Message, Is.EqualTo("The Unity.Collections.NativeArray`1[System.Int32] Fill.Values is allocated with Temp memory. Temp memory containers cannot be used when scheduling a job, use TempJob instead."));
            new Fill { Values = temp, Value = 3 }.Run();
            Assert.That(temp[3], Is.EqualTo(3));
            temp.Dispose();
        }

        [Test]
        public void MainThreadMayNotTouchWhatAScheduledJobWritesUntilItIsCompleted()
        {
            var values = new NativeArray<int>(4, Allocator.TempJob);
            JobHandle h = new Fill { Values = values, Value = 5 }.Schedule();
            var e = Assert.Throws<InvalidOperationException>(() => { var _ = values[0]; });
            Assert.That(e.Message, Is.EqualTo("The previously scheduled job JobSafetyTests:Fill writes to the Unity.Collections.NativeArray`1[System.Int32] Fill.Values. " +
                "You must call JobHandle.Complete() on the job JobSafetyTests:Fill, before you can read from the Unity.Collections.NativeArray`1[System.Int32] safely."));
            int workers = JobsUtility.JobWorkerCount;
            bool ran;
            try
            {
                JobsUtility.JobWorkerCount = JobsUtility.JobWorkerMaximumCount;
                JobHandle.ScheduleBatchedJobs();
                ran = System.Threading.SpinWait.SpinUntil(() => h.IsCompleted, 5000);
            }
            finally { JobsUtility.JobWorkerCount = workers; }
            Assert.That(ran, Is.True, "the job ran on a worker");
            Assert.Throws<InvalidOperationException>(() => values[0] = 1, "but only Complete gives the array back");
            Assert.Throws<InvalidOperationException>(() => values.Dispose(), "nor may it be deallocated");
            h.Complete();
            Assert.That(values[0], Is.EqualTo(5));
            values.Dispose();
        }

        [Test]
        public void MainThreadMayReadButNotWriteWhatAScheduledJobReads()
        {
            var values = new NativeArray<int>(new[] { 1, 2, 3 }, Allocator.TempJob);
            using var total = new NativeArray<int>(1, Allocator.TempJob);
            JobHandle h = new Sum { Values = values, Total = total }.Schedule();
            Assert.That(values[2], Is.EqualTo(3));
            var e = Assert.Throws<InvalidOperationException>(() => values[0] = 9);
            StringAssert.StartsWith("The previously scheduled job JobSafetyTests:Sum reads from the Unity.Collections.NativeArray`1[System.Int32] Sum.Values.", e.Message);
            h.Complete();
            values[0] = 9;
            Assert.That(total[0], Is.EqualTo(6));
            values.Dispose();
        }

        [Test]
        public void TwoJobsWritingOneArrayNeedADependency()
        {
            using var values = new NativeArray<int>(4, Allocator.TempJob);
            JobHandle first = new Fill { Values = values, Value = 1 }.Schedule();
            var e = Assert.Throws<InvalidOperationException>(() => new Fill { Values = values, Value = 2 }.Schedule());
            Assert.That(e.Message, Is.EqualTo("The previously scheduled job JobSafetyTests:Fill writes to the Unity.Collections.NativeArray`1[System.Int32] Fill.Values. " +
                "You are trying to schedule a new job JobSafetyTests:Fill, which writes to the same Unity.Collections.NativeArray`1[System.Int32] (via Fill.Values). " +
                "To guarantee safety, you must include JobSafetyTests:Fill as a dependency of the newly scheduled job."));
            JobHandle second = new Fill { Values = values, Value = 2 }.Schedule(JobHandle.CombineDependencies(first, default));
            Assert.That(JobHandle.CheckFenceIsDependencyOrDidSyncFence(second, first), Is.True);
            second.Complete();
            Assert.That(values[0], Is.EqualTo(2), "in dependency order");
            Assert.That(first.IsCompleted, Is.True);
        }

        [Test]
        public void AReaderAfterAWriterNeedsADependencyToo()
        {
            using var values = new NativeArray<int>(4, Allocator.TempJob);
            using var total = new NativeArray<int>(1, Allocator.TempJob);
            JobHandle fill = new Fill { Values = values, Value = 2 }.Schedule();
            Assert.Throws<InvalidOperationException>(() => new Sum { Values = values, Total = total }.Schedule());
            new Sum { Values = values, Total = total }.Schedule(fill).Complete();
            Assert.That(total[0], Is.EqualTo(8));
        }

        [Test]
        public void WritingAReadOnlyContainerOrReadingAWriteOnlyOneInAJobThrows()
        {
            using var values = new NativeArray<int>(1, Allocator.TempJob);
            using var output = new NativeArray<int>(1, Allocator.TempJob);
            // Unity logs a job's exception (and completes the job): the test runner fails a test on an unexpected one.
            LogAssert.Expect(LogType.Exception, "InvalidOperationException: The Unity.Collections.NativeArray`1[System.Int32] has been declared as [ReadOnly] in the job, but you are writing to it.");
            new WritesReadOnly { Values = values }.Schedule().Complete();
            LogAssert.Expect(LogType.Exception, new Regex(@"has been declared as \[WriteOnly\] in the job, but you are reading from it\.$"));
            new ReadsWriteOnly { Values = values, Out = output }.Schedule().Complete();
            var e = Assert.Throws<InvalidOperationException>(() => new WritesReadOnly { Values = values }.Run());
            StringAssert.Contains("[ReadOnly]", e.Message, "Run executes on the caller's thread: the exception reaches it");
        }

        [Test]
        public void AParallelForBatchMayOnlyTouchItsOwnIndicesUnlessRestrictionIsDisabled()
        {
            using var values = new NativeArray<int>(64, Allocator.TempJob);
            LogAssert.Expect(LogType.Exception, new Regex(@"^IndexOutOfRangeException: Index \d+ is out of restricted IJobParallelFor range \[\d+\.\.\.\d+\] in ReadWriteBuffer"));
            new WritesNeighbour { Values = values }.Schedule(values.Length, 8).Complete();
            new WritesNeighbourFreely { Values = values }.Schedule(values.Length - 1, 8).Complete();
            Assert.That(values[1], Is.EqualTo(0));
            Assert.That(values[63], Is.EqualTo(62));
        }

        [Test]
        public void ContainersInNestedStructsAreCheckedToo()
        {
            using var values = new NativeArray<int>(1, Allocator.TempJob);
            var h = new HoldsNested { Data = new Nested { Inner = values } }.Schedule();
            Assert.Throws<InvalidOperationException>(() => { var _ = values[0]; });
            h.Complete();
            Assert.That(values[0], Is.EqualTo(7));
        }

        struct HoldsAManagedArray : IJob
        {
            public int[] Values;
            public void Execute() { }
        }

        struct SchedulesInside : IJob
        {
            public NativeArray<int> Values;
            public void Execute() => new Fill { Values = Values, Value = 1 }.Schedule().Complete();
        }

        [Test]
        public void AJobStructWithAReferenceTypeFieldIsRefused()
        {
            var e = Assert.Throws<InvalidOperationException>(() => new HoldsAManagedArray { Values = new int[1] }.Schedule());
            Assert.That(e.Message, Is.EqualTo("HoldsAManagedArray.Values is not a value type. Job structs may not contain any reference types."));
        }

        [Test]
        public void AJobCannotScheduleJobsAndAFailingJobsDependentsStillRun()
        {
            using var values = new NativeArray<int>(2, Allocator.TempJob);
            using var total = new NativeArray<int>(1, Allocator.TempJob);
            LogAssert.Expect(LogType.Exception, "InvalidOperationException: Jobs can only be scheduled and completed from the main thread, not from inside a job.");
            JobHandle failed = new SchedulesInside { Values = values }.Schedule();
            new Sum { Values = values, Total = total }.Schedule(failed).Complete();
            Assert.That(total[0], Is.EqualTo(0), "the dependent ran after the failed job");
        }

        [Test]
        public void DisposingWhatWasNeverCreatedOrAViewIsAllowed()
        {
            Assert.DoesNotThrow(() => default(NativeArray<int>).Dispose());
            Assert.That(default(NativeArray<int>).Dispose(default).IsCompleted, Is.True);
            var values = new NativeArray<int>(4, Allocator.TempJob);
            var view = values.GetSubArray(1, 2);
            view.Dispose();
            Assert.That(view.IsCreated, Is.False);
            values[1] = 3;
            Assert.That(values[1], Is.EqualTo(3), "disposing the view leaves the array alone");
            values.Dispose();
        }

        [Test]
        public void UnassignedAndDisposedContainersCannotBeScheduled()
        {
            var e = Assert.Throws<InvalidOperationException>(() => new Fill().Schedule());
            StringAssert.Contains("Fill.Values has not been assigned or constructed", e.Message);
            var values = new NativeArray<int>(1, Allocator.TempJob);
            values.Dispose();
            Assert.Throws<InvalidOperationException>(() => new Fill { Values = values }.Schedule());
            var d = Assert.Throws<ObjectDisposedException>(() => { var _ = values[0]; });
            StringAssert.Contains("has been deallocated, it is not allowed to access it", d.Message);
        }

        [Test]
        public void DisposeWithAJobHandleFreesTheArrayAfterTheJob()
        {
            long since = LiveAllocations.NextSerial;
            var values = new NativeArray<int>(4, Allocator.Persistent);
            JobHandle fill = new Fill { Values = values, Value = 1 }.Schedule();
            JobHandle disposed = values.Dispose(fill);
            Assert.That(values.IsCreated, Is.False, "unusable on the main thread at once");
            Assert.That(LiveAllocations.PersistentSince(since).Count, Is.EqualTo(1), "freed only when the dispose job runs");
            disposed.Complete();
            Assert.That(LiveAllocations.PersistentSince(since), Is.Empty);
        }

        [Test]
        public void APersistentAllocationLeftAliveFailsTheTest()
        {
            var scope = new PlayerLoopScopeAttribute();
            scope.BeforeTest(null);
            var leaked = new NativeArray<float>(3, Allocator.Persistent);
            var e = Assert.Throws<AssertionException>(() => scope.AfterTest(null));
            StringAssert.Contains("A Native Collection has not been disposed, resulting in a memory leak", e.Message);
            StringAssert.Contains("NativeArray`1[System.Single]", e.Message);
            leaked.Dispose();
            scope.BeforeTest(null);
            new NativeArray<int>(1, Allocator.Persistent).Dispose();
            Assert.DoesNotThrow(() => scope.AfterTest(null));
        }

        [Test]
        public void SchedulingAllocatesNoManagedMemoryOnceWarm()
        {
            using var values = new NativeArray<int>(1024, Allocator.Persistent);
            using var total = new NativeArray<int>(1, Allocator.Persistent);
            void Frame()
            {
                JobHandle h = new Fill { Values = values, Value = 1 }.Schedule();
                h = new WritesNeighbourFreely { Values = values }.Schedule(values.Length - 1, 64, h);
                h = JobHandle.CombineDependencies(h, default);
                h = new Sum { Values = values, Total = total }.Schedule(h);
                h.Complete();
            }
            for (int i = 0; i < 100; i++) Frame();
            long before = GC.GetAllocatedBytesForCurrentThread();
            const int frames = 1000, jobsPerFrame = 4;
            for (int i = 0; i < frames; i++) Frame();
            // Any allocation is at least 24 bytes: fewer bytes than jobs means none per job (a wait handle the
            // runtime creates lazily the first time the main thread blocks on the workers is the only one seen).
            Assert.That(GC.GetAllocatedBytesForCurrentThread() - before, Is.LessThan(frames * jobsPerFrame));
        }
    }
}
