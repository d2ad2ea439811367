using System;
using System.Collections.Generic;
using System.Threading;
using Unity.Jobs.LowLevel.Unsafe;

namespace Unity.Jobs
{
    /// <summary>
    /// Harness-only: the kicked jobs, executed as Unity's job system executes them (Unity manual, "Job system overview":
    /// worker threads take jobs from the job queue while the main thread goes on, and the main thread helps while it waits
    /// in Complete; "Job dependencies": a job starts only once the jobs it depends on are done). A kick
    /// (<see cref="Kick"/>: ScheduleBatchedJobs, Complete, IsCompleted) adds jobs to the graph and wakes the workers, then
    /// returns; the workers (<see cref="JobsUtility.JobWorkerCount"/> of them) and a main thread waiting in Complete
    /// (<see cref="Help"/>) each take the next unit of work of a ready job: a whole IJob / IJobFor.Schedule, or one batch
    /// of a parallel job (several threads take batches of one job at once); a CombineDependencies record or a parallel job
    /// with no batch has none and finishes as soon as it is ready. Among ready jobs the lowest sequence goes first; a
    /// thread that finishes a job runs the first of its dependents that became ready with one unit next, as a worker picks
    /// up a chain's next job. With no worker, kicked jobs wait for the main thread's Complete.
    /// Two transform jobs that share a hierarchy, one of them writing it, are ordered as kicked: the shim's reading of
    /// Unity's transform hierarchy fences (native code, not in UnityCsReference; the manual's IJobParallelForTransform
    /// promises that a hierarchy is processed on one thread), since a TransformAccess reads its parents' poses.
    /// <para>
    /// Locks: <see cref="s_Lock"/> guards the ready heap and the sleeping threads; each record's own lock guards its
    /// dependents against the job finishing while a kick adds one (a kick holds s_Lock only to push). A record's pending
    /// count starts at 1 (the kick's hold) so that it cannot become ready while its dependencies are being added. The
    /// finishing thread frees [DeallocateOnJobCompletion] containers, closes the record (no dependent can be added after),
    /// readies its dependents and sets Executed last: the main thread may sync a record (back to its pool) only once it
    /// reads Executed, when no other thread touches it any more. Nothing is allocated once the arrays have grown.
    /// </para>
    /// </summary>
    static class JobGraph
    {
        static readonly object s_Lock = new object();
        static JobRecord[] s_Ready = new JobRecord[64];     // min-heap by sequence: ready jobs with unclaimed units
        static int s_ReadyCount;
        static int s_Sleeping;                              // threads in Monitor.Wait(s_Lock)
        static volatile bool s_MainWaiting;                 // the main thread waits in Help for a record's Executed
        static readonly List<(long Sequence, Exception Error)> s_Failed = new List<(long, Exception)>();

        // Main thread only: the kicked transform jobs that may still run (for the fences).
        static readonly List<(JobRecord Record, int Version)> s_Transforms = new List<(JobRecord, int)>();

        // Per thread: ready records to push, and records being closed.
        [ThreadStatic] static List<JobRecord> t_Push;
        [ThreadStatic] static Stack<JobRecord> t_Closing;

        static Thread[] s_Workers;

        /// <summary>
        /// Adds <paramref name="records"/>[0, count) (scheduled, in sequence order) to the graph (main thread) and wakes the
        /// workers when <paramref name="wake"/>. Complete's kick does not: its main thread takes the first unit it may run
        /// and wakes them when more is ready, before it sleeps, or when it returns (<see cref="Help"/>), so a job the main
        /// thread runs at once costs no worker wake-up.
        /// </summary>
        internal static void Kick(JobRecord[] records, int count, bool wake)
        {
            if (JobsUtility.JobWorkerCount > 0) EnsureWorkers();
            if (count == 0)
            {
                if (wake) WakeForReady();
                return;
            }
            List<JobRecord> push = Scratch();
            for (int i = 0; i < count; i++)
            {
                JobRecord r = records[i];
                r.Units = r.UnitCount;
                r.UnitsClaimed = 0;
                r.UnitsLeft = r.Units;
                r.Pending = 1; // Closed is false since the record was rented (Sync resets it)
                for (int d = 0; d < r.DependencyCount; d++)
                {
                    JobHandle h = r.Dependencies[d];
                    if (h.m_Record != null && h.m_Record.Version == h.m_Version) AddEdge(h.m_Record, r);
                }
                if (r is ITransformFence transforms) FenceTransforms(r, transforms);
                if (Interlocked.Decrement(ref r.Pending) == 0) Ready(r, push);
            }
            Push(push, wake);
        }

        /// <summary>Wakes the sleeping threads when ready jobs wait (jobs pushed by a kick that woke nobody).</summary>
        static void WakeForReady()
        {
            if (Volatile.Read(ref s_ReadyCount) > 0)
                lock (s_Lock) WakeIfReady();
        }

        /// <summary>Under s_Lock: wakes the sleeping threads if any job is ready.</summary>
        static void WakeIfReady()
        {
            if (s_ReadyCount > 0 && s_Sleeping > 0) Monitor.PulseAll(s_Lock);
        }

        /// <summary>Makes <paramref name="dependent"/> wait for <paramref name="job"/> unless it already finished.</summary>
        static void AddEdge(JobRecord job, JobRecord dependent)
        {
            Interlocked.Increment(ref dependent.Pending); // first: job's finisher may release the edge at once
            bool added;
            lock (job)
            {
                added = !job.Closed;
                if (added) job.AddDependent(dependent);
            }
            if (!added) Interlocked.Decrement(ref dependent.Pending); // the kick's hold keeps it above 0
        }

        /// <summary>Orders a transform job after the kicked ones that share a hierarchy with it, one of them writing it.</summary>
        static void FenceTransforms(JobRecord r, ITransformFence transforms)
        {
            for (int i = s_Transforms.Count - 1; i >= 0; i--)
            {
                var (earlier, version) = s_Transforms[i];
                if (earlier.Version != version || Volatile.Read(ref earlier.Closed))
                {
                    s_Transforms[i] = s_Transforms[s_Transforms.Count - 1];
                    s_Transforms.RemoveAt(s_Transforms.Count - 1);
                    continue;
                }
                if (!((ITransformFence)earlier).Overlaps(transforms)) continue;
                AddEdge(earlier, r);
                r.AddFence(earlier); // for Complete's walk of what r waits for
            }
            s_Transforms.Add((r, r.Version));
        }

        /// <summary>A record whose dependencies are done: one with work goes to <paramref name="push"/>, one without finishes here.</summary>
        static void Ready(JobRecord r, List<JobRecord> push)
        {
            if (r.Units > 0) push.Add(r);
            else Close(r, push, false, 0);
        }

        /// <summary>
        /// The main thread in Complete: runs units of ready jobs that <paramref name="target"/> depends on (or the target's
        /// own) until it is executed, sleeping while none is ready; the other ready jobs are the workers'. The records
        /// it may run carry <paramref name="walk"/> in <see cref="JobRecord.HelpWalk"/> (set by the caller).
        /// </summary>
        internal static void Help(JobRecord target, int walk)
        {
            try { HelpUntil(target, walk); }
            finally { WakeForReady(); } // ready jobs left (Complete's kick woke no worker): the workers start on them now
        }

        static void HelpUntil(JobRecord target, int walk)
        {
            while (!Volatile.Read(ref target.Executed))
            {
                JobRecord r;
                int unit;
                lock (s_Lock)
                {
                    s_MainWaiting = true;
                    Interlocked.MemoryBarrier(); // against a finisher's Executed-then-s_MainWaiting (see Done)
                    int found;
                    while ((found = FindReady(walk)) < 0 && !Volatile.Read(ref target.Executed))
                    {
                        WakeIfReady(); // what it may not run is the workers'
                        s_Sleeping++;
                        Monitor.Wait(s_Lock);
                        s_Sleeping--;
                    }
                    s_MainWaiting = false;
                    if (Volatile.Read(ref target.Executed)) return;
                    r = Claim(found, out unit);
                    WakeIfReady(); // the rest is the workers'
                }
                JobScheduler.t_InJob = true;
                try { Run(r, unit, target, walk); }
                finally { JobScheduler.t_InJob = false; }
            }
        }

        /// <summary>The heap index of the lowest-sequence ready record marked <paramref name="walk"/>, or -1 (under s_Lock).</summary>
        static int FindReady(int walk)
        {
            int found = -1;
            for (int i = 0; i < s_ReadyCount; i++)
                if (s_Ready[i].HelpWalk == walk && (found < 0 || s_Ready[i].Sequence < s_Ready[found].Sequence)) found = i;
            return found;
        }

        /// <summary>Worker <paramref name="index"/>: takes ready units while it is among the JobWorkerCount workers, sleeps otherwise.</summary>
        static void Work(object index)
        {
            JobScheduler.t_InJob = true; // always inside a job: Schedule and Complete throw here
            int me = (int)index;
            while (true)
            {
                JobRecord r;
                int unit;
                lock (s_Lock)
                {
                    while (s_ReadyCount == 0 || me >= JobsUtility.JobWorkerCount)
                    {
                        s_Sleeping++;
                        Monitor.Wait(s_Lock);
                        s_Sleeping--;
                    }
                    r = Claim(0, out unit);
                }
                Run(r, unit, null, 0);
            }
        }

        /// <summary>Takes the next unit of the ready job at heap index <paramref name="index"/> (under s_Lock).</summary>
        static JobRecord Claim(int index, out int unit)
        {
            JobRecord r = s_Ready[index];
            unit = r.UnitsClaimed++;
            if (r.UnitsClaimed == r.Units) RemoveAt(index);
            return r;
        }

        /// <summary>
        /// Runs unit <paramref name="unit"/> of <paramref name="r"/>; the thread finishing a job's last unit finishes it, then
        /// runs the dependent it claimed (a worker any one-unit dependent, the main thread one marked <paramref name="walk"/>
        /// while its <paramref name="target"/> is not done).
        /// </summary>
        static void Run(JobRecord r, int unit, JobRecord target, int walk)
        {
            while (r != null)
            {
                try { r.ExecuteUnit(unit); }
                catch (Exception e) { Interlocked.CompareExchange(ref r.JobError, e, null); }
                if (Interlocked.Decrement(ref r.UnitsLeft) != 0) return;
                bool chain = target == null || !(ReferenceEquals(r, target) || Volatile.Read(ref target.Closed));
                r = Finish(r, chain, walk);
                unit = 0;
            }
        }

        /// <summary>
        /// <paramref name="r"/>'s work is done: <see cref="Close"/>s it, then adds its dependents that became ready to the
        /// heap. Returns the dependent it claimed for this thread, or null.
        /// </summary>
        static JobRecord Finish(JobRecord r, bool chain, int walk)
        {
            List<JobRecord> push = Scratch();
            JobRecord next = Close(r, push, chain, walk);
            Push(push, true);
            return next;
        }

        /// <summary>
        /// Frees <paramref name="first"/>'s containers, closes it (no dependent can be added after), readies its dependents
        /// and sets Executed (<see cref="Done"/>); a dependent with no work is closed in turn, one with work goes to
        /// <paramref name="push"/>, except the first one-unit one (marked <paramref name="walk"/> unless it is 0), which
        /// this thread claims when <paramref name="chain"/>. Returns the claimed record, or null.
        /// </summary>
        static JobRecord Close(JobRecord first, List<JobRecord> push, bool chain, int walk)
        {
            Stack<JobRecord> closing = t_Closing ??= new Stack<JobRecord>();
            closing.Push(first);
            JobRecord next = null;
            while (closing.Count > 0)
            {
                JobRecord r = closing.Pop();
                try { r.DeallocateContainers(); }
                catch (Exception e) { Interlocked.CompareExchange(ref r.JobError, e, null); }
                lock (r) r.Closed = true;
                for (int d = 0; d < r.DependentCount; d++)
                {
                    JobRecord dependent = r.Dependents[d];
                    if (Interlocked.Decrement(ref dependent.Pending) != 0) continue;
                    if (dependent.Units == 0) closing.Push(dependent);
                    else if (chain && next == null && dependent.Units == 1 && (walk == 0 || dependent.HelpWalk == walk))
                    {
                        dependent.UnitsClaimed = 1; // no other thread can reach it: it was in no heap
                        next = dependent;
                    }
                    else push.Add(dependent);
                }
                Done(r);
            }
            return next;
        }

        /// <summary>The closed record's last touches: its dependents forgotten, its failure kept for the main thread, then Executed.</summary>
        static void Done(JobRecord r)
        {
            Array.Clear(r.Dependents, 0, r.DependentCount);
            r.DependentCount = 0;
            if (r.JobError != null)
                lock (s_Lock) s_Failed.Add((r.Sequence, r.JobError));
            Volatile.Write(ref r.Executed, true);
            Interlocked.MemoryBarrier(); // Executed before reading s_MainWaiting (Help sets it before reading Executed)
            if (s_MainWaiting)
                lock (s_Lock) Monitor.PulseAll(s_Lock);
        }

        static List<JobRecord> Scratch()
        {
            List<JobRecord> push = t_Push ??= new List<JobRecord>();
            push.Clear();
            return push;
        }

        /// <summary>Adds the ready records to the heap and, when <paramref name="wake"/>, wakes the sleeping threads.</summary>
        static void Push(List<JobRecord> push, bool wake)
        {
            if (push.Count == 0) return;
            lock (s_Lock)
            {
                foreach (var r in push) HeapPush(r);
                if (wake && s_Sleeping > 0) Monitor.PulseAll(s_Lock);
            }
            push.Clear();
        }

        /// <summary>The failures of executed jobs not yet logged, in schedule order; each one is removed before it is returned.</summary>
        internal static Exception NextFailure()
        {
            lock (s_Lock)
            {
                if (s_Failed.Count == 0) return null;
                int first = 0;
                for (int i = 1; i < s_Failed.Count; i++) if (s_Failed[i].Sequence < s_Failed[first].Sequence) first = i;
                Exception e = s_Failed[first].Error;
                s_Failed.RemoveAt(first);
                return e;
            }
        }

        /// <summary>Wakes the workers after JobWorkerCount changed (a worker sleeps while its index is not below it).</summary>
        internal static void WorkerCountChanged()
        {
            if (JobsUtility.JobWorkerCount > 0) EnsureWorkers();
            if (s_Workers != null) lock (s_Lock) Monitor.PulseAll(s_Lock);
        }

        static void EnsureWorkers()
        {
            if (s_Workers != null) return;
            s_Workers = new Thread[JobsUtility.JobWorkerMaximumCount];
            for (int i = 0; i < s_Workers.Length; i++)
            {
                s_Workers[i] = new Thread(Work) { IsBackground = true, Name = $"Worker {i}" };
                s_Workers[i].Start(i);
            }
        }

        static void HeapPush(JobRecord r)
        {
            if (s_ReadyCount == s_Ready.Length) Array.Resize(ref s_Ready, s_Ready.Length * 2);
            SiftUp(s_ReadyCount++, r);
        }

        /// <summary>Removes the heap's entry at <paramref name="index"/>: the last entry takes its place and sifts down, then up.</summary>
        static void RemoveAt(int index)
        {
            JobRecord last = s_Ready[--s_ReadyCount];
            s_Ready[s_ReadyCount] = null;
            if (index == s_ReadyCount) return;
            int i = index;
            while (true)
            {
                int child = 2 * i + 1;
                if (child >= s_ReadyCount) break;
                if (child + 1 < s_ReadyCount && s_Ready[child + 1].Sequence < s_Ready[child].Sequence) child++;
                if (s_Ready[child].Sequence >= last.Sequence) break;
                s_Ready[i] = s_Ready[child];
                i = child;
            }
            SiftUp(i, last);
        }

        /// <summary>Places <paramref name="r"/> at the hole <paramref name="i"/> or above it, moving larger parents down.</summary>
        static void SiftUp(int i, JobRecord r)
        {
            while (i > 0)
            {
                int parent = (i - 1) >> 1;
                if (s_Ready[parent].Sequence <= r.Sequence) break;
                s_Ready[i] = s_Ready[parent];
                i = parent;
            }
            s_Ready[i] = r;
        }
    }
}
