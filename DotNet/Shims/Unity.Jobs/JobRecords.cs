using System;
using System.Collections.Generic;

namespace Unity.Jobs
{
    /// <summary>An IJob: Execute once.</summary>
    sealed class SingleJobRecord<T> : JobRecord<T> where T : struct, IJob
    {
        static readonly Stack<SingleJobRecord<T>> s_Pool = new Stack<SingleJobRecord<T>>();

        internal static SingleJobRecord<T> Rent(T data)
        {
            var r = s_Pool.Count > 0 ? s_Pool.Pop() : new SingleJobRecord<T>();
            r.Data = data;
            return r;
        }

        internal override void Execute() => Data.Execute();
        internal override void ReturnToPool() { Data = default; s_Pool.Push(this); }
    }

    /// <summary>
    /// A job that runs Execute(i) for i in [0, Length). In parallel, batches of BatchSize indices, each on its own copy of
    /// the job data whose writable containers are restricted to the batch's indices (Unity's ReadWriteBuffer rule);
    /// otherwise one pass on one thread (IJobFor.Schedule).
    /// </summary>
    abstract class IndexedJobRecord<T> : JobRecord<T> where T : struct
    {
        internal int Length, BatchSize;
        internal bool Parallel;

        protected void Set(T data, int length, int batchSize, bool parallel)
        {
            Data = data;
            Length = length;
            BatchSize = Math.Max(1, batchSize);
            Parallel = parallel;
        }

        internal override void Execute()
        {
            if (!Parallel)
            {
                ExecuteBatch(-1);
                return;
            }
            int batches = (Length + BatchSize - 1) / BatchSize;
            for (int b = 0; b < batches; b++) ExecuteBatch(b);
        }

        internal override int UnitCount => Parallel ? (Length + BatchSize - 1) / BatchSize : 1;

        internal override void ExecuteUnit(int unit) => ExecuteBatch(Parallel ? unit : -1);

        /// <summary>Runs batch <paramref name="batch"/> (-1: all of [0, Length) unrestricted) on its own copy of the job data.</summary>
        public abstract void ExecuteBatch(int batch);

        /// <summary>A batch's index range, and its copy of the job data restricted to it (with collections checks).</summary>
        protected T BatchCopy(int batch, out int begin, out int end)
        {
            begin = batch < 0 ? 0 : batch * BatchSize;
            end = batch < 0 ? Length : Math.Min(Length, begin + BatchSize);
            T job = Data;
#if ENABLE_UNITY_COLLECTIONS_CHECKS
            if (batch >= 0) JobReflection<T>.Restrict(ref job, begin, end - 1);
#endif
            return job;
        }

        internal static void CheckLength(int length)
        {
            if (length < 0) throw new ArgumentOutOfRangeException(nameof(length), length, "arrayLength must be >= 0");
        }
    }

    /// <summary>An IJobParallelFor.</summary>
    sealed class ParallelForJobRecord<T> : IndexedJobRecord<T> where T : struct, IJobParallelFor
    {
        static readonly Stack<ParallelForJobRecord<T>> s_Pool = new Stack<ParallelForJobRecord<T>>();

        internal static ParallelForJobRecord<T> Rent(T data, int length, int batchSize)
        {
            CheckLength(length);
            var r = s_Pool.Count > 0 ? s_Pool.Pop() : new ParallelForJobRecord<T>();
            r.Set(data, length, batchSize, true);
            return r;
        }

        public override void ExecuteBatch(int batch)
        {
            T job = BatchCopy(batch, out int begin, out int end);
            for (int i = begin; i < end; i++) job.Execute(i);
        }

        internal override void ReturnToPool() { Data = default; s_Pool.Push(this); }
    }

    /// <summary>An IJobFor, scheduled on one thread or in parallel.</summary>
    sealed class ForJobRecord<T> : IndexedJobRecord<T> where T : struct, IJobFor
    {
        static readonly Stack<ForJobRecord<T>> s_Pool = new Stack<ForJobRecord<T>>();

        internal static ForJobRecord<T> Rent(T data, int length, int batchSize, bool parallel)
        {
            CheckLength(length);
            var r = s_Pool.Count > 0 ? s_Pool.Pop() : new ForJobRecord<T>();
            r.Set(data, length, batchSize, parallel);
            return r;
        }

        public override void ExecuteBatch(int batch)
        {
            T job = BatchCopy(batch, out int begin, out int end);
            for (int i = begin; i < end; i++) job.Execute(i);
        }

        internal override void ReturnToPool() { Data = default; s_Pool.Push(this); }
    }
}
