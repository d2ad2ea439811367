using System;
using System.Collections.Generic;
using System.Threading;
using Unity.Jobs.LowLevel.Unsafe;

namespace Unity.Jobs
{
    /// <summary>
    /// Harness-only: the job queue. As in Unity, Schedule only queues a job (a batch); a kick starts the queued jobs:
    /// JobHandle.ScheduleBatchedJobs, and Complete and IsCompleted, which kick the batch first (UnityCsReference 2022.3
    /// Runtime/Jobs/ScriptBindings/JobHandle.bindings.cs: ScheduleBatchedJobsAndComplete, ScheduleBatchedJobsAndIsCompleted).
    /// A kick hands the jobs to <see cref="JobGraph"/> and returns at once: the worker threads run them while the main thread
    /// goes on, and a Complete waits for its job, helping with ready jobs meanwhile.
    /// With ENABLE_UNITY_COLLECTIONS_CHECKS, Schedule checks each container the job holds as Unity's safety system does
    /// (which is what makes jobs that may run at the same time free of conflicts), and until the job is completed the main
    /// thread may not touch what it writes, nor write what it reads. Schedule, Complete and Run are main-thread calls
    /// (calling them from inside a job, on any thread, throws); none allocates once the record pools are warm. An exception
    /// a scheduled job throws is logged with Debug.LogException on the main thread at the next Complete, IsCompleted or
    /// ScheduleBatchedJobs after it failed (those pending at one call in schedule order; Unity logs it from the job
    /// system), and its dependents still run, as in
    /// Unity; Run executes on the calling thread at once and lets it propagate. A job struct holding a reference-type field
    /// is refused, as Unity's job reflection refuses it.
    /// </summary>
    static class JobScheduler
    {
        static JobRecord[] s_Queue = new JobRecord[64];
        static int s_Queued;                 // scheduled, not yet kicked: the batch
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
            if (isRun)
            {
                RunNow(record);
                return new JobHandle(record, record.Version);
            }
            if (s_Queued == s_Queue.Length) Array.Resize(ref s_Queue, s_Queue.Length * 2);
            s_Queue[s_Queued++] = record;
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

        /// <summary>Run: executes the job on the calling thread now (its Complete rethrows what it threw).</summary>
        static void RunNow(JobRecord record)
        {
            t_InJob = true;
            try { record.Execute(); }
            catch (Exception e) { record.Error = e; }
            finally { t_InJob = false; }
            try { record.DeallocateContainers(); }
            catch (Exception e) { record.Error ??= e; }
            record.Executed = true;
        }

        /// <summary>
        /// ScheduleBatchedJobs: hands every queued job to the graph, where the workers start on them, then logs the failures
        /// of jobs already executed. A kick from inside a job starts nothing: Schedule is refused there, so the thread has
        /// no batch of its own (the main thread's is kicked by its next Complete, IsCompleted or ScheduleBatchedJobs).
        /// </summary>
        internal static void Kick()
        {
            if (t_InJob) return;
            KickBatch(true);
            LogFailures();
        }

        /// <summary>Hands the batch to the graph, waking the workers when <paramref name="wake"/> (see JobGraph.Kick).</summary>
        static void KickBatch(bool wake)
        {
            int queued = s_Queued;
            s_Queued = 0;
            JobGraph.Kick(s_Queue, queued, wake);
            Array.Clear(s_Queue, 0, queued);
        }

        /// <summary>Logs the failures of executed jobs, in schedule order; a log handler that throws leaves the rest for the next call.</summary>
        static void LogFailures()
        {
            Exception e;
            while ((e = JobGraph.NextFailure()) != null) UnityEngine.Debug.LogException(e);
        }

        /// <summary>IsCompleted: kicks the batch (as Unity's ScheduleBatchedJobsAndIsCompleted) and reads whether the job executed.</summary>
        internal static bool IsCompleted(JobHandle h)
        {
            Kick();
            return !IsLive(h) || Volatile.Read(ref h.m_Record.Executed);
        }

        const string NestedCall = "Jobs can only be scheduled and completed from the main thread, not from inside a job.";

        /// <summary>Kicks the batch, waits for the job (helping with ready jobs), then syncs it and everything it depends on; rethrows a Run job's exception.</summary>
        internal static void Complete(JobHandle h)
        {
            CheckMainThread();
            if (h.m_Record == null) return; // Unity: a default handle (jobGroup 0) returns before the kick
            if (!IsLive(h))
            {
                Kick(); // completed before: still kicks the batch, as ScheduleBatchedJobsAndComplete does
                return;
            }
            if (!h.m_Record.IsRun)
            {
                KickBatch(false); // the main thread takes the first unit itself (see JobGraph.Kick); failures logged below
                JobGraph.Help(h.m_Record, MarkWaitedFor(h.m_Record));
            }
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
            // Its dependencies are closed (finished) but may still be in their finisher's last touches: wait for Executed.
            foreach (var r in synced)
            {
                var spin = new SpinWait();
                while (!Volatile.Read(ref r.Executed)) spin.SpinOnce();
                r.Sync();
            }
            synced.Clear();
            LogFailures();
            if (error != null) System.Runtime.ExceptionServices.ExceptionDispatchInfo.Capture(error).Throw();
        }

        static readonly List<JobRecord> s_Synced = new List<JobRecord>();
        static int s_HelpWalk;

        /// <summary>Marks <paramref name="target"/> and the jobs it waits for, not yet executed, as those Complete may run (JobGraph.Help).</summary>
        static int MarkWaitedFor(JobRecord target)
        {
            int walk = ++s_HelpWalk;
            if (walk == 0) walk = ++s_HelpWalk; // 0 is the workers' "any"
            s_Stack.Clear();
            target.HelpWalk = walk;
            s_Stack.Push(target);
            while (s_Stack.Count > 0)
            {
                JobRecord r = s_Stack.Pop();
                for (int d = 0; d < r.DependencyCount; d++) MarkWaitedFor(r.Dependencies[d], walk);
                for (int f = 0; f < r.FenceCount; f++) MarkWaitedFor(r.FencedBy[f], walk);
            }
            return walk;
        }

        static void MarkWaitedFor(JobHandle h, int walk)
        {
            if (!IsLive(h) || h.m_Record.HelpWalk == walk || Volatile.Read(ref h.m_Record.Executed)) return;
            h.m_Record.HelpWalk = walk;
            s_Stack.Push(h.m_Record);
        }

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
