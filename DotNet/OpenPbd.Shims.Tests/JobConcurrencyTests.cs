using System;
using System.Collections.Generic;
using System.Threading;
using NUnit.Framework;
using Unity.Collections;
using Unity.Collections.LowLevel.Unsafe;
using Unity.Jobs;
using Unity.Jobs.LowLevel.Unsafe;
using UnityEngine;
using UnityEngine.TestTools;

namespace OpenPbd.Shims.Tests
{
    /// <summary>
    /// Kicked jobs run as Unity's job system runs them (manual, "Job system overview" / "Job dependencies"): independent
    /// jobs at the same time on the workers and the completing thread, each only after its dependencies. The overlap tests
    /// rendezvous two jobs that can only both succeed when they run at once (each waits, with a timeout, for the other), so
    /// a sequential scheduler fails them after the timeout rather than hanging.
    /// </summary>
    public class JobConcurrencyTests
    {
        const int RendezvousMilliseconds = 5000;
        static readonly ManualResetEventSlim[] s_Arrived = { new ManualResetEventSlim(false), new ManualResetEventSlim(false) };
        static int s_Counter;
        int m_SavedWorkers;

        [SetUp]
        public void SetUp()
        {
            m_SavedWorkers = JobsUtility.JobWorkerCount;
            if (JobsUtility.JobWorkerCount == 0) Assert.Ignore("no worker threads");
            foreach (var e in s_Arrived) e.Reset();
            s_Counter = 0;
        }

        [TearDown]
        public void TearDown() => JobsUtility.JobWorkerCount = m_SavedWorkers;

        /// <summary>Signals side <paramref name="side"/> and waits for the other one: true if both were running at once.</summary>
        static bool Rendezvous(int side)
        {
            s_Arrived[side].Set();
            return s_Arrived[1 - side].Wait(RendezvousMilliseconds);
        }

        struct RendezvousJob : IJob
        {
            public int Side;
            public NativeArray<int> Met;     // [0]: 1 if the other side was running too; [1]: the thread
            public void Execute()
            {
                Met[0] = Rendezvous(Side) ? 1 : 0;
                Met[1] = Thread.CurrentThread.ManagedThreadId;
            }
        }

        struct AddJob : IJob
        {
            public NativeArray<int> Values;
            public int Amount;
            public void Execute() { for (int i = 0; i < Values.Length; i++) Values[i] += Amount; }
        }

        [Test]
        public void TwoIndependentChainsRunAtTheSameTime()
        {
            using var a = new NativeArray<int>(2, Allocator.Persistent);
            using var b = new NativeArray<int>(2, Allocator.Persistent);
            // Two chains, as two soft bodies schedule them: step -> rendezvous -> step.
            JobHandle ha = new AddJob { Values = a, Amount = 10 }.Schedule();
            ha = new RendezvousJob { Side = 0, Met = a }.Schedule(ha);
            JobHandle hb = new AddJob { Values = b, Amount = 10 }.Schedule();
            hb = new RendezvousJob { Side = 1, Met = b }.Schedule(hb);
            ha = new AddJob { Values = a, Amount = 100 }.Schedule(ha);
            hb = new AddJob { Values = b, Amount = 100 }.Schedule(hb);
            JobHandle.CombineDependencies(ha, hb).Complete();
            Assert.That(a[0] - 100, Is.EqualTo(1), "chain A met chain B while both were running");
            Assert.That(b[0] - 100, Is.EqualTo(1), "chain B met chain A while both were running");
            Assert.That(a[1] - 100, Is.Not.EqualTo(b[1] - 100), "on two threads");
        }

        [Test]
        public void ScheduleBatchedJobsStartsTheJobsAndReturnsWhileTheyRun()
        {
            using var a = new NativeArray<int>(2, Allocator.Persistent);
            JobHandle h = new RendezvousJob { Side = 0, Met = a }.Schedule();
            JobHandle.ScheduleBatchedJobs();
            bool met = Rendezvous(1); // the main thread, not in a job: only a worker can be running the other side
            h.Complete();
            Assert.That(met, Is.True, "the kicked job ran on a worker while the main thread went on");
            Assert.That(a[0], Is.EqualTo(1));
            Assert.That(a[1], Is.Not.EqualTo(Thread.CurrentThread.ManagedThreadId));
        }

        [Test]
        public void IsCompletedKicksTheBatch()
        {
            using var a = new NativeArray<int>(2, Allocator.Persistent);
            JobHandle h = new RendezvousJob { Side = 0, Met = a }.Schedule();
            bool completed = h.IsCompleted; // as Unity's ScheduleBatchedJobsAndIsCompleted: starts the batch
            bool met = Rendezvous(1);
            h.Complete();
            Assert.That(completed, Is.False, "the job waits for the main thread's side");
            Assert.That(met, Is.True, "IsCompleted started it on a worker");
        }

        [Test]
        public void CompleteKicksTheWholeBatchButRunsOnlyWhatItWaitsFor()
        {
            using var a = new NativeArray<int>(2, Allocator.Persistent);
            using var b = new NativeArray<int>(1, Allocator.Persistent);
            JobHandle other = new RendezvousJob { Side = 0, Met = a }.Schedule(); // scheduled first, not waited for
            JobHandle mine = new AddJob { Values = b, Amount = 5 }.Schedule();
            mine.Complete();
            Assert.That(b[0], Is.EqualTo(5));
            bool met = Rendezvous(1); // the other job was started by that Complete, on a worker
            other.Complete();
            Assert.That(met, Is.True, "Complete kicked the job it does not wait for, and left it to a worker");
            Assert.That(a[1], Is.Not.EqualTo(Thread.CurrentThread.ManagedThreadId));
        }

        [Test]
        public void CompletingAnAlreadyCompletedHandleStillKicksTheBatch()
        {
            using var a = new NativeArray<int>(2, Allocator.Persistent);
            using var b = new NativeArray<int>(1, Allocator.Persistent);
            JobHandle done = new AddJob { Values = b, Amount = 1 }.Schedule();
            done.Complete();
            JobHandle queued = new RendezvousJob { Side = 0, Met = a }.Schedule();
            done.Complete(); // Unity's Complete calls ScheduleBatchedJobsAndComplete for any handle it ever named
            bool met = Rendezvous(1);
            queued.Complete();
            Assert.That(met, Is.True, "the queued job was started by the second Complete");
        }

        struct ThrowAfterJob : IJob
        {
            public int Id;
            public int WaitForCounter; // spins (up to the timeout) until s_Counter reaches it
            public NativeArray<int> Order; // [0]: the order it failed in
            public void Execute()
            {
                var clock = System.Diagnostics.Stopwatch.StartNew();
                while (Volatile.Read(ref s_Counter) < WaitForCounter && clock.ElapsedMilliseconds < RendezvousMilliseconds) Thread.Yield();
                Order[0] = Interlocked.Increment(ref s_Counter);
                throw new InvalidOperationException("job " + Id);
            }
        }

        [Test]
        public void JobExceptionsAreLoggedInScheduleOrderWhateverOrderTheyFailIn()
        {
            using var firstOrder = new NativeArray<int>(1, Allocator.Persistent);
            using var secondOrder = new NativeArray<int>(1, Allocator.Persistent);
            var logged = new List<string>();
            Application.LogCallback record = (text, stack, type) => { if (type == LogType.Exception) logged.Add(text); };
            Application.logMessageReceived += record;
            try
            {
                LogAssert.Expect(LogType.Exception, "InvalidOperationException: job 1");
                LogAssert.Expect(LogType.Exception, "InvalidOperationException: job 2");
                JobHandle first = new ThrowAfterJob { Id = 1, WaitForCounter = 1, Order = firstOrder }.Schedule(); // fails second
                JobHandle second = new ThrowAfterJob { Id = 2, WaitForCounter = 0, Order = secondOrder }.Schedule();
                JobHandle.CombineDependencies(first, second).Complete();
            }
            finally { Application.logMessageReceived -= record; }
            Assert.That(secondOrder[0], Is.EqualTo(1), "the second one failed first (both ran at once)");
            Assert.That(firstOrder[0], Is.EqualTo(2));
            Assert.That(logged, Is.EqualTo(new[] { "InvalidOperationException: job 1", "InvalidOperationException: job 2" }));
        }

        [Test]
        public void WithNoWorkerAKickedJobWaitsForTheMainThreadsComplete()
        {
            JobsUtility.JobWorkerCount = 0;
            using var a = new NativeArray<int>(1, Allocator.Persistent);
            JobHandle h = new AddJob { Values = a, Amount = 3 }.Schedule();
            JobHandle.ScheduleBatchedJobs();
            Thread.Sleep(20);
            Assert.That(h.IsCompleted, Is.False, "no thread but the main one runs jobs");
            h.Complete();
            Assert.That(a[0], Is.EqualTo(3));
        }

        struct RendezvousBatchJob : IJobParallelFor
        {
            public int Side;
            public NativeArray<int> Met;
            public void Execute(int i) { if (i == 0) Met[0] = Rendezvous(Side) ? 1 : 0; }
        }

        [Test]
        public void BatchesOfIndependentParallelJobsInterleave()
        {
            using var a = new NativeArray<int>(4, Allocator.Persistent);
            using var b = new NativeArray<int>(4, Allocator.Persistent);
            JobHandle ha = new RendezvousBatchJob { Side = 0, Met = a }.Schedule(a.Length, 1);
            JobHandle hb = new RendezvousBatchJob { Side = 1, Met = b }.Schedule(b.Length, 1);
            JobHandle.CombineDependencies(ha, hb).Complete();
            Assert.That(a[0], Is.EqualTo(1), "a batch of the first job ran while a batch of the second did");
            Assert.That(b[0], Is.EqualTo(1));
        }

        struct StampJob : IJob
        {
            public NativeArray<int> Order;
            public int Spin;
            public void Execute()
            {
                Thread.SpinWait(Spin);
                Order[0] = Interlocked.Increment(ref s_Counter);
            }
        }

        [Test]
        public void DependenciesAreHonouredUnderConcurrency()
        {
            const int rounds = 50;
            var arrays = new List<NativeArray<int>>();
            NativeArray<int> New() { var n = new NativeArray<int>(1, Allocator.Persistent); arrays.Add(n); return n; }
            try
            {
                for (int round = 0; round < rounds; round++)
                {
                    // A -> B -> C beside a diamond P -> (Q, R) -> Combine -> S, and a free job.
                    NativeArray<int> a = New(), b = New(), c = New(), p = New(), q = New(), r = New(), s = New(), free = New();
                    JobHandle ha = new StampJob { Order = a, Spin = 200 }.Schedule();
                    JobHandle hp = new StampJob { Order = p }.Schedule();
                    JobHandle hb = new StampJob { Order = b }.Schedule(ha);
                    JobHandle hq = new StampJob { Order = q, Spin = 500 }.Schedule(hp);
                    JobHandle hr = new StampJob { Order = r }.Schedule(hp);
                    JobHandle hf = new StampJob { Order = free }.Schedule();
                    JobHandle hc = new StampJob { Order = c }.Schedule(hb);
                    JobHandle hs = new StampJob { Order = s }.Schedule(JobHandle.CombineDependencies(hq, hr));
                    JobHandle.CombineDependencies(hc, hs, hf).Complete();
                    Assert.That(a[0], Is.LessThan(b[0]));
                    Assert.That(b[0], Is.LessThan(c[0]));
                    Assert.That(p[0], Is.LessThan(q[0]));
                    Assert.That(p[0], Is.LessThan(r[0]));
                    Assert.That(s[0], Is.GreaterThan(Math.Max(q[0], r[0])), "after both branches of the diamond");
                    Assert.That(free[0], Is.GreaterThan(0));
                }
            }
            finally { foreach (var n in arrays) n.Dispose(); }
        }

        struct ThrowJob : IJob { public void Execute() => throw new InvalidOperationException("concurrent boom"); }

        [Test]
        public void AJobsExceptionIsLoggedOnTheMainThreadAndItsDependentsRun()
        {
            using var after = new NativeArray<int>(1, Allocator.Persistent);
            using var other = new NativeArray<int>(1, Allocator.Persistent);
            LogAssert.Expect(LogType.Exception, "InvalidOperationException: concurrent boom");
            JobHandle h = new ThrowJob().Schedule();
            h = new AddJob { Values = after, Amount = 7 }.Schedule(h);
            JobHandle o = new AddJob { Values = other, Amount = 1 }.Schedule();
            Assert.DoesNotThrow(() => JobHandle.CombineDependencies(h, o).Complete(), "as in Unity, the job system logs it");
            Assert.That(after[0], Is.EqualTo(7), "the dependent still ran");
            Assert.That(other[0], Is.EqualTo(1));
        }

        [Test]
        public void ALogHandlerThatThrowsLeavesTheQueueWhole([Values(0, 1)] int workers)
        {
            JobsUtility.JobWorkerCount = workers; // 0: the main thread runs both in Complete; 1: a worker may run one
            using var after = new NativeArray<int>(1, Allocator.Persistent);
            Application.LogCallback throwing = (text, stack, type) => { if (text.Contains("concurrent boom")) throw new ApplicationException("handler"); };
            Application.logMessageReceived += throwing;
            JobHandle a, b;
            try
            {
                LogAssert.Expect(LogType.Exception, "InvalidOperationException: concurrent boom");
                a = new ThrowJob().Schedule();
                b = new AddJob { Values = after, Amount = 7 }.Schedule(workers == 0 ? a : default);
                Assert.Throws<ApplicationException>(() => JobHandle.CombineDependencies(a, b).Complete(), "the handler's exception reaches the caller");
            }
            finally { Application.logMessageReceived -= throwing; }
            Assert.That(a.IsCompleted, Is.True, "the failed job is done, not lost");
            JobHandle.CombineDependencies(a, b).Complete();
            Assert.That(after[0], Is.EqualTo(7), "the other job ran, now or at this Complete");
            var next = new AddJob { Values = after, Amount = 1 }.Schedule();
            next.Complete();
            Assert.That(after[0], Is.EqualTo(8), "and the queue takes new jobs");
        }

        struct EmptyJob : IJob { public void Execute() { } }

        struct NestedScheduleJob : IJob
        {
            public int Side;
            public NativeArray<int> Result; // [0]: Schedule threw the main-thread error; [1]: Complete did; [2]: the thread
            public void Execute()
            {
                Rendezvous(Side); // both sides running: one of them is on a worker thread
                Result[2] = Thread.CurrentThread.ManagedThreadId;
                try { new EmptyJob().Schedule(); }
                catch (InvalidOperationException e) when (e.Message.Contains("main thread")) { Result[0] = 1; }
                try { default(JobHandle).Complete(); }
                catch (InvalidOperationException e) when (e.Message.Contains("main thread")) { Result[1] = 1; }
            }
        }

        [Test]
        public void ScheduleAndCompleteFromAJobOnAWorkerThreadThrow()
        {
            using var a = new NativeArray<int>(3, Allocator.Persistent);
            using var b = new NativeArray<int>(3, Allocator.Persistent);
            JobHandle ha = new NestedScheduleJob { Side = 0, Result = a }.Schedule();
            JobHandle hb = new NestedScheduleJob { Side = 1, Result = b }.Schedule();
            JobHandle.CombineDependencies(ha, hb).Complete();
            int main = Thread.CurrentThread.ManagedThreadId;
            Assert.That(a[2] != main || b[2] != main, Is.True, "one of the jobs ran on a worker thread");
            Assert.That(new[] { a[0], a[1], b[0], b[1] }, Is.EqualTo(new[] { 1, 1, 1, 1 }), "Schedule and Complete threw on both threads");
        }

        struct ConsumeJob : IJob
        {
            [ReadOnly, DeallocateOnJobCompletion] public NativeArray<int> Input;
            public NativeArray<int> Output;
            public void Execute() => Output[0] = Input[0] + 1;
        }

        [Test]
        public void DeallocateOnJobCompletionAndDisposeJobFreeUnderConcurrency()
        {
            using var outA = new NativeArray<int>(1, Allocator.Persistent);
            using var outB = new NativeArray<int>(1, Allocator.Persistent);
            long serial = LiveAllocations.NextSerial;
            var inA = new NativeArray<int>(new[] { 41 }, Allocator.Persistent);
            var inB = new NativeArray<int>(new[] { 9 }, Allocator.Persistent);
            var scratch = new NativeArray<int>(16, Allocator.Persistent);
            JobHandle ha = new ConsumeJob { Input = inA, Output = outA }.Schedule();
            JobHandle hb = new ConsumeJob { Input = inB, Output = outB }.Schedule();
            JobHandle hs = new AddJob { Values = scratch, Amount = 1 }.Schedule();
            hs = scratch.Dispose(hs);
            Assert.That(LiveAllocations.PersistentSince(serial).Count, Is.EqualTo(3), "not yet run");
            JobHandle.CombineDependencies(ha, hb, hs).Complete();
            Assert.That(LiveAllocations.PersistentSince(serial), Is.Empty, "freed after the jobs");
            Assert.That(outA[0], Is.EqualTo(42));
            Assert.That(outB[0], Is.EqualTo(10));
        }

        struct MixJob : IJob
        {
            public NativeArray<int> Target;
            [ReadOnly] public NativeArray<int> A, B;
            public int Factor;
            public void Execute() { for (int i = 0; i < Target.Length; i++) Target[i] = Mix(Target[i], A[i], B[(i + 1) % B.Length], Factor); }
        }

        struct MixParallelJob : IJobParallelFor
        {
            public NativeArray<int> Target;
            [ReadOnly] public NativeArray<int> A, B;
            public int Factor;
            public void Execute(int i) => Target[i] = Mix(Target[i], A[i], B[(i + 1) % B.Length], Factor);
        }

        struct MixForJob : IJobFor
        {
            public NativeArray<int> Target;
            [ReadOnly] public NativeArray<int> A, B;
            public int Factor;
            public void Execute(int i) => Target[i] = Mix(Target[i], A[i], B[(i + 1) % B.Length], Factor);
        }

        static int Mix(int target, int a, int b, int factor) => unchecked(target * factor + a - 3 * b + 1);

        [Test]
        public void ARandomJobGraphGivesTheSequentialResult()
        {
            const int arrays = 8, length = 96, jobs = 300;
            var random = new System.Random(1234);
            var native = new NativeArray<int>[arrays];
            var expected = new int[arrays][];
            var lastWriter = new JobHandle[arrays];
            var readers = new JobHandle[arrays];   // every reader since the last write, combined
            var all = new List<JobHandle>();
            for (int k = 0; k < arrays; k++)
            {
                expected[k] = new int[length];
                for (int i = 0; i < length; i++) expected[k][i] = random.Next(-1000, 1000);
                native[k] = new NativeArray<int>(expected[k], Allocator.Persistent);
            }
            try
            {
                for (int j = 0; j < jobs; j++)
                {
                    int t = random.Next(arrays), a, b;
                    do a = random.Next(arrays); while (a == t);
                    do b = random.Next(arrays); while (b == t || b == a);
                    int factor = random.Next(-3, 4);
                    // What the safety system asks for: after the last writer of every array, and of the target's readers.
                    JobHandle deps = JobHandle.CombineDependencies(lastWriter[t], readers[t], lastWriter[a]);
                    deps = JobHandle.CombineDependencies(deps, lastWriter[b]);
                    JobHandle h;
                    switch (random.Next(4))
                    {
                        case 0: h = new MixJob { Target = native[t], A = native[a], B = native[b], Factor = factor }.Schedule(deps); break;
                        case 1: h = new MixParallelJob { Target = native[t], A = native[a], B = native[b], Factor = factor }.Schedule(length, 1 + random.Next(40), deps); break;
                        case 2: h = new MixForJob { Target = native[t], A = native[a], B = native[b], Factor = factor }.ScheduleParallel(length, 1 + random.Next(40), deps); break;
                        default: h = new MixForJob { Target = native[t], A = native[a], B = native[b], Factor = factor }.Schedule(length, deps); break;
                    }
                    var e = expected;
                    var next = new int[length];
                    for (int i = 0; i < length; i++) next[i] = Mix(e[t][i], e[a][i], e[b][(i + 1) % length], factor);
                    expected[t] = next;
                    lastWriter[t] = h;
                    readers[t] = default;
                    readers[a] = JobHandle.CombineDependencies(readers[a], h);
                    readers[b] = JobHandle.CombineDependencies(readers[b], h);
                    all.Add(h);
                    if (random.Next(40) == 0) JobHandle.ScheduleBatchedJobs();
                }
                foreach (var h in all) h.Complete();
                for (int k = 0; k < arrays; k++) Assert.That(native[k].ToArray(), Is.EqualTo(expected[k]), $"array {k}");
            }
            finally
            {
                foreach (var r in readers) r.Complete();
                foreach (var n in native) n.Dispose();
            }
        }

        [Test]
        public void AGraphOfIndependentChainsAllocatesNothingOnceWarm()
        {
            using var a = new NativeArray<int>(256, Allocator.Persistent);
            using var b = new NativeArray<int>(256, Allocator.Persistent);
            using var c = new NativeArray<int>(256, Allocator.Persistent);
            void Frame()
            {
                JobHandle ha = new AddJob { Values = a, Amount = 1 }.Schedule();
                JobHandle hb = new MixParallelJob { Target = b, A = c, B = c, Factor = 1 }.Schedule(b.Length, 16, default(JobHandle));
                ha = new AddJob { Values = a, Amount = 2 }.Schedule(JobHandle.CombineDependencies(ha, hb));
                JobHandle hc = new AddJob { Values = b, Amount = 3 }.Schedule(hb);
                JobHandle.CombineDependencies(ha, hc).Complete();
            }
            for (int i = 0; i < 100; i++) Frame();
            long before = GC.GetAllocatedBytesForCurrentThread();
            const int frames = 1000, jobsPerFrame = 6;
            for (int i = 0; i < frames; i++) Frame();
            Assert.That(GC.GetAllocatedBytesForCurrentThread() - before, Is.LessThan(frames * jobsPerFrame));
        }
    }
}
