using System;
using System.Collections.Generic;
using Unity.Jobs.LowLevel.Unsafe;
using UnityEngine;
using UnityEngine.Jobs;

namespace Unity.Jobs
{
    /// <summary>A scheduled transform job as the Transform fences see it.</summary>
    interface ITransformFence
    {
        bool WritesTransforms { get; }
        bool Fences(Transform root);
        void CompleteFence();
        /// <summary>Whether this job and <paramref name="other"/> use a common hierarchy and one of them writes it.</summary>
        bool Overlaps(ITransformFence other);
    }

    /// <summary>
    /// An IJobParallelForTransform (see <see cref="IJobParallelForTransformExtensions"/> for the batching). At Schedule the
    /// record copies the job data and the array's order: for a read-write job the valid Transforms grouped by root (a
    /// counting sort over the roots, found with a stamp on each root, so nothing is allocated once the record's buffers
    /// are large enough), for a read-only job every entry. Pooled per job type, like the other records.
    /// </summary>
    sealed class TransformJobRecord<T> : JobRecord<T>, ITransformFence where T : struct, IJobParallelForTransform
    {
        static readonly Stack<TransformJobRecord<T>> s_Pool = new Stack<TransformJobRecord<T>>();

        Transform[] m_Transforms = Array.Empty<Transform>(); // in execution order; null: invalid (read-only jobs)
        int[] m_UserIndices = Array.Empty<int>();            // the array index of each
        int m_Count;
        int[] m_Groups = Array.Empty<int>();                 // scratch: the root group of each array index, -1 if invalid
        int[] m_GroupEnds = Array.Empty<int>();              // per root group: count, then write cursor, then end
        Transform[] m_Roots = Array.Empty<Transform>();      // the distinct roots, fenced until the job is completed
        int m_RootCount;
        int[] m_BatchEnds = Array.Empty<int>();
        int m_BatchCount;
        bool m_ReadOnly, m_Fenced;

        internal static JobHandle Schedule(ref T data, TransformAccessArray transforms, bool readOnly, int batchSize, JobHandle dependsOn, bool isRun)
        {
            JobScheduler.CheckMainThread(); // before the pool: it is the main thread's
            TransformArrayData array = transforms.GetTransformAccessArrayForSchedule();
            var record = s_Pool.Count > 0 ? s_Pool.Pop() : new TransformJobRecord<T>();
            record.Data = data;
            record.m_ReadOnly = readOnly;
            if (readOnly) record.TakeArrayOrder(array, batchSize);
            else record.TakeHierarchyOrder(array);
            // Run reads the hierarchies here and now: like any main-thread access, it waits for the jobs writing them.
            if (isRun) for (int r = 0; r < record.m_RootCount; r++) record.m_Roots[r].Fence(false);
            JobHandle handle = JobScheduler.Schedule(record, dependsOn, isRun); // on failure the record went back to the pool
            if (!isRun && record.m_RootCount > 0)
            {
                TransformFences.Register(record, record.m_Roots, record.m_RootCount, !readOnly);
                record.m_Fenced = true;
            }
            return handle;
        }

        static void Ensure<E>(ref E[] buffer, int length)
        {
            if (buffer.Length < length) Array.Resize(ref buffer, Math.Max(length, buffer.Length * 2));
        }

        /// <summary>A root group for <paramref name="t"/>'s root (stamped for this schedule), added if new.</summary>
        int GroupOf(Transform t, int stamp)
        {
            Transform root = t.RootRaw;
            if (root.m_JobStamp != stamp)
            {
                root.m_JobStamp = stamp;
                root.m_JobGroup = m_RootCount;
                Ensure(ref m_Roots, m_RootCount + 1);
                Ensure(ref m_GroupEnds, m_RootCount + 1);
                m_Roots[m_RootCount] = root;
                m_GroupEnds[m_RootCount] = 0;
                m_RootCount++;
            }
            return root.m_JobGroup;
        }

        static bool Valid(Transform t) => !(t is null) && !t.m_Destroyed;

        void TakeHierarchyOrder(TransformArrayData array)
        {
            int n = array.Length;
            Ensure(ref m_Groups, n);
            Ensure(ref m_Transforms, n);
            Ensure(ref m_UserIndices, n);
            int stamp = TransformFences.NextStamp();
            int valid = 0;
            for (int i = 0; i < n; i++)
            {
                Transform t = array.Items[i];
                if (!Valid(t)) { m_Groups[i] = -1; continue; }
                int g = GroupOf(t, stamp);
                m_Groups[i] = g;
                m_GroupEnds[g]++;
                valid++;
            }
            for (int g = 0, start = 0; g < m_RootCount; g++)
            {
                int count = m_GroupEnds[g];
                m_GroupEnds[g] = start;
                start += count;
            }
            for (int i = 0; i < n; i++)
            {
                int g = m_Groups[i];
                if (g < 0) continue;
                int slot = m_GroupEnds[g]++;
                m_Transforms[slot] = array.Items[i];
                m_UserIndices[slot] = i;
            }
            m_Count = valid;
            // Whole hierarchies per batch, about valid / batches Transforms each.
            int jobs = array.DesiredJobCount > 0 ? array.DesiredJobCount : JobsUtility.JobWorkerCount + 1;
            int batches = Math.Min(jobs, m_RootCount);
            Ensure(ref m_BatchEnds, Math.Max(1, batches));
            m_BatchCount = 0;
            if (valid == 0) return;
            for (int g = 0; g < m_RootCount; g++)
            {
                int end = m_GroupEnds[g];
                if (m_BatchCount < batches - 1 && (long)end * batches >= (long)valid * (m_BatchCount + 1)) m_BatchEnds[m_BatchCount++] = end;
            }
            if (m_BatchCount == 0 || m_BatchEnds[m_BatchCount - 1] < valid) m_BatchEnds[m_BatchCount++] = valid;
        }

        void TakeArrayOrder(TransformArrayData array, int batchSize)
        {
            int n = array.Length;
            Ensure(ref m_Transforms, n);
            Ensure(ref m_UserIndices, n);
            int stamp = TransformFences.NextStamp();
            for (int i = 0; i < n; i++)
            {
                Transform t = array.Items[i];
                bool valid = Valid(t);
                m_Transforms[i] = valid ? t : null;
                m_UserIndices[i] = i;
                if (valid) GroupOf(t, stamp);
            }
            m_Count = n;
            long size = Math.Max(1, batchSize);
            int batches = (int)((n + size - 1) / size);
            Ensure(ref m_BatchEnds, batches);
            for (int b = 0; b < batches; b++) m_BatchEnds[b] = (int)Math.Min(n, (b + 1) * size);
            m_BatchCount = batches;
        }

        internal override void Execute()
        {
            for (int b = 0; b < m_BatchCount; b++) ExecuteBatch(b);
        }

        internal override int UnitCount => m_BatchCount;

        internal override void ExecuteUnit(int unit) => ExecuteBatch(unit);

        /// <summary>Runs batch <paramref name="batch"/> on its own copy of the job data, each Execute restricted to its index.</summary>
        public void ExecuteBatch(int batch)
        {
            int begin = batch == 0 ? 0 : m_BatchEnds[batch - 1], end = m_BatchEnds[batch];
            T job = Data;
            for (int s = begin; s < end; s++)
            {
                int index = m_UserIndices[s];
#if ENABLE_UNITY_COLLECTIONS_CHECKS
                JobReflection<T>.Restrict(ref job, index, index);
#endif
                job.Execute(index, new TransformAccess(m_Transforms[s], m_ReadOnly));
            }
        }

        public bool WritesTransforms => !m_ReadOnly;

        public bool Fences(Transform root)
        {
            for (int r = 0; r < m_RootCount; r++) if (ReferenceEquals(m_Roots[r], root)) return true;
            return false;
        }

        public bool Overlaps(ITransformFence other)
        {
            if (!WritesTransforms && !other.WritesTransforms) return false;
            for (int r = 0; r < m_RootCount; r++) if (other.Fences(m_Roots[r])) return true;
            return false;
        }

        public void CompleteFence() => JobScheduler.Complete(new JobHandle(this, Version));

        internal override void ReturnToPool()
        {
            if (m_Fenced) TransformFences.Release(this, m_Roots, m_RootCount, !m_ReadOnly);
            m_Fenced = false;
            Array.Clear(m_Transforms, 0, m_Count);
            Array.Clear(m_Roots, 0, m_RootCount);
            m_Count = m_RootCount = m_BatchCount = 0;
            Data = default;
            s_Pool.Push(this);
        }
    }

    /// <summary>
    /// Harness-only: the fences transform jobs put on the roots of the hierarchies they use until they are completed, and
    /// the hook through which main-thread access to a fenced hierarchy completes them (Transform.s_SyncFences).
    /// </summary>
    static class TransformFences
    {
        static readonly List<ITransformFence> s_Pending = new List<ITransformFence>();
        static readonly Action<Transform, bool> s_Sync = Sync;
        static int s_Stamp;

        internal static int NextStamp() => ++s_Stamp;

        internal static void Register(ITransformFence job, Transform[] roots, int count, bool writes)
        {
            Transform.s_SyncFences = s_Sync;
            for (int r = 0; r < count; r++)
                if (writes) roots[r].m_WriteFences++;
                else roots[r].m_ReadFences++;
            Transform.s_Fences += count;
            s_Pending.Add(job);
        }

        internal static void Release(ITransformFence job, Transform[] roots, int count, bool writes)
        {
            for (int r = 0; r < count; r++)
                if (writes) roots[r].m_WriteFences--;
                else roots[r].m_ReadFences--;
            Transform.s_Fences -= count;
            s_Pending.Remove(job);
        }

        /// <summary>Completes, one at a time, the pending jobs on <paramref name="root"/> that the access conflicts with.</summary>
        static void Sync(Transform root, bool write)
        {
            while (true)
            {
                ITransformFence found = null;
                foreach (var job in s_Pending)
                    if ((write || job.WritesTransforms) && job.Fences(root)) { found = job; break; }
                if (found == null) return;
                found.CompleteFence();
            }
        }
    }
}
