using System;
using System.Threading.Tasks;
using Unity.Jobs.LowLevel.Unsafe;

namespace Unity.Jobs
{
    /// <summary>Schedule and Run for <see cref="IJob"/> (Unity.Jobs.IJobExtensions).</summary>
    public static class IJobExtensions
    {
        public static JobHandle Schedule<T>(this T jobData, JobHandle dependsOn = default) where T : struct, IJob =>
            JobHandle.After(dependsOn, () => jobData.Execute());

        public static void Run<T>(this T jobData) where T : struct, IJob => jobData.Execute();
    }

    /// <summary>Schedule and Run for <see cref="IJobParallelFor"/> (Unity.Jobs.IJobParallelForExtensions).</summary>
    public static class IJobParallelForExtensions
    {
        public static JobHandle Schedule<T>(this T jobData, int arrayLength, int innerloopBatchCount, JobHandle dependsOn = default)
            where T : struct, IJobParallelFor =>
            JobHandle.After(dependsOn, () => ParallelBatches.Run(jobData, arrayLength, innerloopBatchCount));

        public static void Run<T>(this T jobData, int arrayLength) where T : struct, IJobParallelFor
        {
            for (int i = 0; i < arrayLength; i++) jobData.Execute(i);
        }
    }

    /// <summary>Schedule, ScheduleParallel and Run for <see cref="IJobFor"/> (Unity.Jobs.IJobForExtensions).</summary>
    public static class IJobForExtensions
    {
        public static JobHandle Schedule<T>(this T jobData, int arrayLength, JobHandle dependency) where T : struct, IJobFor =>
            JobHandle.After(dependency, () => { for (int i = 0; i < arrayLength; i++) jobData.Execute(i); });

        public static JobHandle ScheduleParallel<T>(this T jobData, int arrayLength, int innerloopBatchCount, JobHandle dependency)
            where T : struct, IJobFor =>
            JobHandle.After(dependency, () => ParallelBatches.Run(new ForAsParallelFor<T> { Job = jobData }, arrayLength, innerloopBatchCount));

        public static void Run<T>(this T jobData, int arrayLength) where T : struct, IJobFor
        {
            for (int i = 0; i < arrayLength; i++) jobData.Execute(i);
        }
    }

    /// <summary>Lets an <see cref="IJobFor"/> run through the parallel batch loop.</summary>
    struct ForAsParallelFor<T> : IJobParallelFor where T : struct, IJobFor
    {
        public T Job;
        public void Execute(int index) => Job.Execute(index);
    }

    /// <summary>
    /// Splits [0, length) into batches of innerloopBatchCount indices spread over the job threads
    /// (at most <see cref="JobsUtility.JobWorkerCount"/> + 1). Each batch gets its own copy of the job struct.
    /// </summary>
    static class ParallelBatches
    {
        internal static void Run<T>(T jobData, int length, int batchSize) where T : struct, IJobParallelFor
        {
            if (length < 0) throw new ArgumentOutOfRangeException(nameof(length), length, "arrayLength must be >= 0");
            if (batchSize < 1) batchSize = 1;
            int batches = (length + batchSize - 1) / batchSize;
            int threads = JobsUtility.ParallelThreads;
            if (threads <= 1 || batches <= 1)
            {
                for (int i = 0; i < length; i++) jobData.Execute(i);
                return;
            }
            var options = new ParallelOptions { MaxDegreeOfParallelism = threads };
            Parallel.For(0, batches, options, b =>
            {
                T job = jobData;
                int end = Math.Min(length, (b + 1) * batchSize);
                for (int i = b * batchSize; i < end; i++) job.Execute(i);
            });
        }
    }
}
