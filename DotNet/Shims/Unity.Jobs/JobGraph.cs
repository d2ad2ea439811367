using System;
using System.Collections.Generic;
using System.Threading;
using Unity.Jobs.LowLevel.Unsafe;

namespace Unity.Jobs
{
    /// <summary>
    /// Harness-only: executes a window of kicked jobs as Unity's job system does (Unity manual, "Job system overview" and
    /// "Job dependencies"; JobHandle in UnityCsReference Runtime/Jobs/ScriptBindings/JobHandle.bindings.cs): the kicking
    /// thread and the woken workers each take the next unit of work of a ready job, a job being ready once every
    /// dependency in the window has executed (dependencies are scheduled earlier, so each is executed or in the window).
    /// A unit is a whole IJob / IJobFor.Schedule, or one batch of a parallel job (several threads take batches of one job at
    /// once); a CombineDependencies record or a parallel job with no batch has none and finishes as soon as it is ready.
    /// Among ready jobs the lowest sequence goes first, which keeps one chain in schedule order; a thread that finishes a
    /// job whose only dependent waits for nothing else runs that dependent next, as a worker picks up a chain's next job. The thread finishing a
    /// job's last unit marks it Executed, frees its [DeallocateOnJobCompletion] containers and readies its dependents.
    /// Exceptions are kept per job (the first one) for the main thread to log after the window.
    /// Two transform jobs that share a hierarchy, one of them writing it, are ordered as scheduled: the shim's reading of
    /// Unity's transform hierarchy fences (native code, not in UnityCsReference; the manual's IJobParallelForTransform
    /// promises that a hierarchy is processed on one thread), since a TransformAccess reads its parents' poses.
    /// State is static and reused: nothing is allocated once the arrays have grown.
    /// </summary>
    static class JobGraph
    {
        static readonly object s_Lock = new object();
        static JobRecord[] s_Queue;
        static int s_Start;
        static int[] s_Ready = new int[64];                 // min-heap of window indices: ready jobs with unclaimed units
        static int s_ReadyCount;
        static int s_Remaining;                             // jobs of the window not yet finished
        static int s_Waiting;                               // threads waiting for ready work
        static readonly Stack<JobRecord> s_Finish = new Stack<JobRecord>();

        /// <summary>Executes queue[start, start + count) on this thread and the workers; returns when all ran.</summary>
        internal static void Execute(JobRecord[] queue, int start, int count)
        {
            s_Queue = queue;
            s_Start = start;
            if (s_Ready.Length < count) Array.Resize(ref s_Ready, Math.Max(count, s_Ready.Length * 2));
            s_ReadyCount = 0;
            s_Remaining = count;
            long units = 0;
            for (int i = 0; i < count; i++)
            {
                JobRecord r = queue[start + i];
                r.WindowIndex = i;
                r.Units = r.UnitCount;
                r.UnitsClaimed = 0;
                r.UnitsLeft = r.Units;
                r.PendingDependencies = 0;
                units += r.Units;
                for (int d = 0; d < r.DependencyCount; d++)
                {
                    JobHandle h = r.Dependencies[d];
                    if (h.m_Record == null || h.m_Record.Version != h.m_Version || h.m_Record.Executed) continue;
                    h.m_Record.AddDependent(r);
                    r.PendingDependencies++;
                }
                if (r is ITransformFence transforms)
                    for (int j = 0; j < i; j++)
                        if (queue[start + j] is ITransformFence earlier && !queue[start + j].Executed && earlier.Overlaps(transforms))
                        {
                            queue[start + j].AddDependent(r);
                            r.PendingDependencies++;
                        }
                // Ready now: its dependents come later in the window, and see it Executed if it has no work.
                if (r.PendingDependencies != 0) continue;
                if (r.Units == 0) Finish(r);
                else Push(i);
            }
            int workers = (int)Math.Min(JobsUtility.JobWorkerCount, units - 1);
            if (workers > 0) JobWorkers.RunGraph(workers);
            else Drain();
            for (int i = 0; i < count; i++)
            {
                JobRecord r = queue[start + i];
                Array.Clear(r.Dependents, 0, r.DependentCount);
                r.DependentCount = 0;
            }
            s_Queue = null;
        }

        /// <summary>Takes and runs units of ready jobs until the window is done (the kicking thread and each woken worker).</summary>
        internal static void Drain()
        {
            JobRecord[] queue = s_Queue;
            int start = s_Start;
            while (true)
            {
                JobRecord r;
                int unit;
                lock (s_Lock)
                {
                    while (s_ReadyCount == 0)
                    {
                        if (s_Remaining == 0) return;
                        s_Waiting++;
                        Monitor.Wait(s_Lock);
                        s_Waiting--;
                    }
                    r = queue[start + s_Ready[0]];
                    unit = r.UnitsClaimed++;
                    if (r.UnitsClaimed == r.Units) Pop();
                }
                while (true)
                {
                    try { r.ExecuteUnit(unit); }
                    catch (Exception e) { Interlocked.CompareExchange(ref r.JobError, e, null); }
                    if (Interlocked.Decrement(ref r.UnitsLeft) != 0) break;
                    r.Executed = true;
                    try { r.DeallocateContainers(); }
                    catch (Exception e) { Interlocked.CompareExchange(ref r.JobError, e, null); }
                    JobRecord next = ChainSuccessor(r);
                    if (next != null)
                    {
                        // r's only dependent waits for r alone and is one unit: no other thread can reach it, so this
                        // thread runs it next without the lock (a body's chain of small jobs costs no lock per job).
                        next.PendingDependencies = 0;
                        next.UnitsClaimed = 1;
                        Interlocked.Decrement(ref s_Remaining);
                        r = next;
                        unit = 0;
                        continue;
                    }
                    lock (s_Lock)
                    {
                        ReadyDependents(r);
                        if (s_Waiting > 0 && (s_ReadyCount > 0 || s_Remaining == 0)) Monitor.PulseAll(s_Lock);
                    }
                    break;
                }
            }
        }

        /// <summary>
        /// The dependent <paramref name="done"/> alone still held back and that is a single unit, or null. Its pending count
        /// only falls (under the lock, as its other dependencies finish), so reading 1 here means done was the last.
        /// </summary>
        static JobRecord ChainSuccessor(JobRecord done)
        {
            if (done.DependentCount != 1) return null;
            JobRecord next = done.Dependents[0];
            return Volatile.Read(ref next.PendingDependencies) == 1 && next.Units == 1 ? next : null;
        }

        /// <summary>A job with no work became ready: it is executed at once, and so on down its dependents (under the lock).</summary>
        static void Finish(JobRecord r)
        {
            r.Executed = true;
            try { r.DeallocateContainers(); }
            catch (Exception e) { r.JobError ??= e; }
            ReadyDependents(r);
        }

        /// <summary><paramref name="done"/> executed: one fewer to go, and its dependents may be ready (under the lock).</summary>
        static void ReadyDependents(JobRecord done)
        {
            s_Finish.Push(done);
            while (s_Finish.Count > 0)
            {
                JobRecord r = s_Finish.Pop();
                Interlocked.Decrement(ref s_Remaining);
                for (int d = 0; d < r.DependentCount; d++)
                {
                    JobRecord dependent = r.Dependents[d];
                    if (--dependent.PendingDependencies != 0) continue;
                    if (dependent.Units > 0) { Push(dependent.WindowIndex); continue; }
                    dependent.Executed = true;
                    try { dependent.DeallocateContainers(); }
                    catch (Exception e) { dependent.JobError ??= e; }
                    s_Finish.Push(dependent);
                }
            }
        }

        static void Push(int index)
        {
            int i = s_ReadyCount++;
            while (i > 0)
            {
                int parent = (i - 1) >> 1;
                if (s_Ready[parent] <= index) break;
                s_Ready[i] = s_Ready[parent];
                i = parent;
            }
            s_Ready[i] = index;
        }

        static void Pop()
        {
            int last = s_Ready[--s_ReadyCount];
            int i = 0;
            while (true)
            {
                int child = 2 * i + 1;
                if (child >= s_ReadyCount) break;
                if (child + 1 < s_ReadyCount && s_Ready[child + 1] < s_Ready[child]) child++;
                if (s_Ready[child] >= last) break;
                s_Ready[i] = s_Ready[child];
                i = child;
            }
            s_Ready[i] = last;
        }
    }
}
