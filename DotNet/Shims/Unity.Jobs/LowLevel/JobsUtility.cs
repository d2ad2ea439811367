using System;

namespace Unity.Jobs.LowLevel.Unsafe
{
    /// <summary>Shim of JobsUtility: the worker count that parallel jobs may use.</summary>
    public static class JobsUtility
    {
        static int s_WorkerCount = Math.Max(1, Environment.ProcessorCount - 1);

        /// <summary>Worker threads besides the main thread (Unity's default: cores - 1).</summary>
        public static int JobWorkerMaximumCount => Math.Max(1, Environment.ProcessorCount - 1);

        /// <summary>Worker threads parallel jobs use; setting it bounds the degree of parallelism, as in Unity.</summary>
        public static int JobWorkerCount
        {
            get => s_WorkerCount;
            set
            {
                if (value < 0 || value > JobWorkerMaximumCount)
                    throw new ArgumentOutOfRangeException(nameof(value), value, $"JobWorkerCount must be in [0, {JobWorkerMaximumCount}]");
                s_WorkerCount = value;
                JobGraph.WorkerCountChanged();
            }
        }

        public const int CacheLineSize = 64;

        /// <summary>Threads that execute a parallel job: the workers plus the main thread, which helps in Unity.</summary>
        internal static int ParallelThreads => s_WorkerCount + 1;
    }
}
