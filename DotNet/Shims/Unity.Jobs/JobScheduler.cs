using System;
using System.Collections.Generic;
using Unity.Jobs.LowLevel.Unsafe;

namespace Unity.Jobs
{
    /// <summary>
    /// Harness-only: the job queue. As in Unity, Schedule only queues a job; JobHandle.ScheduleBatchedJobs or a Complete
    /// kicks the queued jobs (up to the completed one), which then run as Unity's job system runs them (Unity manual, "Job
    /// system overview": worker threads take jobs from the queue, and the main thread helps while it waits in Complete;
    /// "Job dependencies": a job starts only once the jobs it depends on are done): the window of kicked jobs is executed
    /// as a dependency graph by the calling thread and <see cref="JobsUtility.JobWorkerCount"/> worker threads
    /// (<see cref="JobGraph"/>), so independent jobs run at the same time and the batches of independent parallel jobs
    /// interleave. A window that cannot overlap (one job, a linear chain, or no workers) runs in schedule order on the
    /// calling thread, a parallel job's batches also on the workers (<see cref="JobWorkers.Run"/>). The kick returns once
    /// every job of the window ran (Unity's ScheduleBatchedJobs returns at once; the shim has no concurrency between the
    /// main thread and running jobs, see development.md).
    /// With ENABLE_UNITY_COLLECTIONS_CHECKS, Schedule checks each container the job holds as Unity's safety system does
    /// (which is what makes jobs that may run at the same time free of conflicts), and until the job is completed the main
    /// thread may not touch what it writes, nor write what it reads. Schedule, Complete and Run are main-thread calls
    /// (calling them from inside a job, on any thread, throws); none allocates once the record pools are warm. An exception
    /// a scheduled job throws is logged with Debug.LogException (on the main thread, after the window, in schedule order)
    /// and its dependents still run, as in Unity; Run executes on the calling thread and lets it propagate. A job struct
    /// holding a reference-type field is refused, as Unity's job reflection refuses it.
    /// </summary>
    static class JobScheduler
    {
        static JobRecord[] s_Queue = new JobRecord[64];
        static int s_Head, s_Tail;
        static long s_Sequence;
        static int s_Walk;
        static readonly Stack<JobRecord> s_Stack = new Stack<JobRecord>();

        /// <summary>
        /// Whether this thread is running a job: always on the worker threads, on the main thread while it executes jobs.
        /// Per thread, since jobs run on the workers and the main thread at once.
        /// </summary>
        [ThreadStatic] internal static bool t_InJob;

        /// <summary>Throws Unity's error for Schedule/Complete/Run from inside a job (called before a record is rented: the pools are the main thread's).</summary>
        internal static void CheckMainThread()
        {
            if (t_InJob) throw new InvalidOperationException(NestedCall);
        }

        /// <summary>Queues <paramref name="record"/> (its data and dependency set): checks its containers first.</summary>
        internal static JobHandle Schedule(JobRecord record, JobHandle dependsOn, bool isRun)
        {
            CheckMainThread();
            if (record.TypeError != null)
            {
                string error = record.TypeError;
                record.Sync();
                throw new InvalidOperationException(error);
            }
            record.AddDependency(dependsOn);
            record.IsRun = isRun;
#if ENABLE_UNITY_COLLECTIONS_CHECKS
            try { record.RegisterFields(); }
            catch
            {
                record.Sync(); // back to the pool unscheduled
                throw;
            }
            record.CommitAccesses();
#endif
            record.Sequence = ++s_Sequence;
            if (s_Tail == s_Queue.Length)
            {
                if (s_Head > 0) { Array.Copy(s_Queue, s_Head, s_Queue, 0, s_Tail - s_Head); s_Tail -= s_Head; Array.Clear(s_Queue, s_Tail, s_Head); s_Head = 0; }
                else Array.Resize(ref s_Queue, s_Queue.Length * 2);
            }
            s_Queue[s_Tail++] = record;
            return new JobHandle(record, record.Version);
        }

        internal static JobHandle Combine(JobHandle a, JobHandle b, JobHandle c)
        {
            int live = (IsLive(a) ? 1 : 0) + (IsLive(b) ? 1 : 0) + (IsLive(c) ? 1 : 0);
            if (live == 0) return default;
            if (live == 1) return IsLive(a) ? a : IsLive(b) ? b : c;
            CheckMainThread();
            var record = CombinedRecord.Rent();
            if (IsLive(a)) record.AddDependency(a);
            if (IsLive(b)) record.AddDependency(b);
            if (IsLive(c)) record.AddDependency(c);
            return Schedule(record, default, false);
        }

        static bool IsLive(JobHandle h) => h.m_Record != null && h.m_Record.Version == h.m_Version;

        /// <summary>Runs every queued job up to and including the one with <paramref name="sequence"/>.</summary>
        internal static void ExecuteThrough(long sequence)
        {
            int end = s_Head;
            while (end < s_Tail && s_Queue[end].Sequence <= sequence) end++;
            // A Run job (always the last of its window: Run completes it at once) executes on the calling thread.
            if (end - s_Head > 1 && s_Queue[end - 1].IsRun) RunWindow(end - 1);
            RunWindow(end);
            if (s_Head == s_Tail) s_Head = s_Tail = 0;
        }

        /// <summary>Executes the queued records [s_Head, end): as a graph when they can overlap, else in order here.</summary>
        static void RunWindow(int end)
        {
            int count = end - s_Head;
            if (count == 0) return;
            if (count > 1 && JobsUtility.JobWorkerCount > 0 && !IsChain(s_Head, end))
            {
                t_InJob = true;
                try { JobGraph.Execute(s_Queue, s_Head, count); }
                finally { t_InJob = false; }
                s_Logged.Clear();
                for (int i = s_Head; i < end; i++)
                {
                    JobRecord r = s_Queue[i];
                    s_Queue[i] = null;
                    Exception e = r.JobError;
                    if (e == null) continue;
                    r.JobError = null;
                    if (r.IsRun) r.Error = e;
                    else s_Logged.Add(e);
                }
                s_Head = end;
                // Logged once the queue is consistent: a log handler that throws leaves no job half done.
                foreach (var e in s_Logged) UnityEngine.Debug.LogException(e);
                s_Logged.Clear();
                return;
            }
            while (s_Head < end)
            {
                JobRecord record = s_Queue[s_Head];
                s_Queue[s_Head++] = null;
                Exception failed = null;
                t_InJob = true;
                try { record.Execute(); }
                catch (Exception e) { failed = e; }
                finally { t_InJob = false; }
                record.Executed = true;
                record.DeallocateContainers();
                if (failed == null) continue;
                if (record.IsRun) record.Error = failed; // Run: rethrown to its caller
                else UnityEngine.Debug.LogException(failed); // after the job is done: a throwing log handler leaves the rest queued
            }
        }

        static readonly List<Exception> s_Logged = new List<Exception>();

        /// <summary>Whether each record of [start, end) depends directly on the one before it (then none can overlap).</summary>
        static bool IsChain(int start, int end)
        {
            for (int i = start + 1; i < end; i++)
            {
                JobRecord r = s_Queue[i], previous = s_Queue[i - 1];
                bool found = false;
                for (int d = 0; d < r.DependencyCount && !found; d++)
                    found = ReferenceEquals(r.Dependencies[d].m_Record, previous) && IsLive(r.Dependencies[d]);
                if (!found) return false;
            }
            return true;
        }

        internal static bool IsCompleted(JobHandle h) => !IsLive(h) || h.m_Record.Executed;

        /// <summary>Runs the job and everything it depends on, then syncs them; rethrows the exception of a Run job.</summary>
        const string NestedCall = "Jobs can only be scheduled and completed from the main thread, not from inside a job.";

        internal static void Complete(JobHandle h)
        {
            CheckMainThread();
            if (!IsLive(h)) return;
            ExecuteThrough(h.m_Record.Sequence);
            Exception error = null;
            s_Stack.Clear();
            s_Stack.Push(h.m_Record);
            int walk = ++s_Walk;
            h.m_Record.Mark = walk;
            var synced = s_Synced;
            synced.Clear();
            while (s_Stack.Count > 0)
            {
                JobRecord r = s_Stack.Pop();
                if (error == null) error = r.Error;
                synced.Add(r);
                for (int d = 0; d < r.DependencyCount; d++)
                {
                    JobHandle dep = r.Dependencies[d];
                    if (IsLive(dep) && dep.m_Record.Mark != walk)
                    {
                        dep.m_Record.Mark = walk;
                        s_Stack.Push(dep.m_Record);
                    }
                }
            }
            foreach (var r in synced) r.Sync();
            synced.Clear();
            if (error != null) System.Runtime.ExceptionServices.ExceptionDispatchInfo.Capture(error).Throw();
        }

        static readonly List<JobRecord> s_Synced = new List<JobRecord>();

        /// <summary>Whether <paramref name="job"/> (not yet synced) is among the dependencies of <paramref name="record"/>, directly or not.</summary>
        internal static bool DependsOn(JobRecord record, JobRecord job)
        {
            int walk = ++s_Walk;
            s_Stack.Clear();
            for (int d = 0; d < record.DependencyCount; d++) Visit(record.Dependencies[d], walk);
            while (s_Stack.Count > 0)
            {
                JobRecord r = s_Stack.Pop();
                if (ReferenceEquals(r, job)) { s_Stack.Clear(); return true; }
                if (r.Sequence < job.Sequence) continue; // scheduled before the job: cannot depend on it
                for (int d = 0; d < r.DependencyCount; d++) Visit(r.Dependencies[d], walk);
            }
            return false;
        }

        static void Visit(JobHandle h, int walk)
        {
            if (!IsLive(h) || h.m_Record.Mark == walk) return;
            h.m_Record.Mark = walk;
            s_Stack.Push(h.m_Record);
        }

        /// <summary>Whether completing <paramref name="handle"/> also completes <paramref name="dependsOn"/>.</summary>
        internal static bool IsDependencyOrSynced(JobHandle handle, JobHandle dependsOn)
        {
            if (!IsLive(dependsOn)) return true;
            if (!IsLive(handle)) return false;
            return ReferenceEquals(handle.m_Record, dependsOn.m_Record) || DependsOn(handle.m_Record, dependsOn.m_Record);
        }
    }
}
