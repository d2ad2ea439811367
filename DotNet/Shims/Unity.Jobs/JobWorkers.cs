using System;
using System.Threading;
using Unity.Jobs.LowLevel.Unsafe;

namespace Unity.Jobs
{
    /// <summary>A job whose work splits into batches that any thread may run.</summary>
    interface IBatchedJob
    {
        void ExecuteBatch(int batch);
    }

    /// <summary>
    /// Harness-only: Unity's worker threads (<see cref="JobsUtility.JobWorkerCount"/> of them, started on first use; a
    /// worker is always "inside a job", so Schedule and Complete throw there). Either a parallel job's batches are taken in
    /// turn by the completing thread and up to JobWorkerCount workers (<see cref="Run"/>), or the kicking thread and the
    /// workers execute a window of jobs as a dependency graph (<see cref="RunGraph"/>); either call returns when every woken
    /// worker is idle again. Nothing is allocated per job.
    /// </summary>
    static class JobWorkers
    {
        static Thread[] s_Threads;
        static readonly SemaphoreSlim s_Wake = new SemaphoreSlim(0);
        static readonly ManualResetEventSlim s_Done = new ManualResetEventSlim(false);
        static IBatchedJob s_Job;
        static int s_NextBatch, s_BatchCount, s_Active;
        static Exception s_Error;
        static bool s_Graph;

        /// <summary>Wakes <paramref name="workers"/> workers to run <see cref="JobGraph.Drain"/> with the calling thread; returns once all left it.</summary>
        internal static void RunGraph(int workers)
        {
            EnsureThreads();
            s_Graph = true;
            s_Active = workers;
            s_Done.Reset();
            s_Wake.Release(workers);
            JobGraph.Drain();
            s_Done.Wait();
            s_Graph = false;
        }

        internal static void Run(IBatchedJob job, int batches)
        {
            int workers = Math.Min(JobsUtility.JobWorkerCount, batches - 1);
            if (workers <= 0)
            {
                for (int b = 0; b < batches; b++) job.ExecuteBatch(b);
                return;
            }
            EnsureThreads();
            s_Job = job;
            s_Error = null;
            s_NextBatch = 0;
            s_BatchCount = batches;
            s_Active = workers;
            s_Done.Reset();
            s_Wake.Release(workers);
            Drain();
            s_Done.Wait();
            s_Job = null;
            if (s_Error != null) System.Runtime.ExceptionServices.ExceptionDispatchInfo.Capture(s_Error).Throw();
        }

        static void Drain()
        {
            IBatchedJob job = s_Job;
            int b;
            while ((b = Interlocked.Increment(ref s_NextBatch) - 1) < s_BatchCount)
            {
                try { job.ExecuteBatch(b); }
                catch (Exception e) { Interlocked.CompareExchange(ref s_Error, e, null); }
            }
        }

        static void EnsureThreads()
        {
            if (s_Threads != null) return;
            s_Threads = new Thread[JobsUtility.JobWorkerMaximumCount];
            for (int i = 0; i < s_Threads.Length; i++)
            {
                s_Threads[i] = new Thread(Work) { IsBackground = true, Name = $"Worker {i}" };
                s_Threads[i].Start();
            }
        }

        static void Work()
        {
            JobScheduler.t_InJob = true;
            while (true)
            {
                s_Wake.Wait();
                if (s_Graph) JobGraph.Drain();
                else Drain();
                if (Interlocked.Decrement(ref s_Active) == 0) s_Done.Set();
            }
        }
    }
}
