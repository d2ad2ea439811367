namespace Unity.Jobs
{
    /// <summary>
    /// Schedule and Run for <see cref="IJob"/> (Unity.Jobs.IJobExtensions, UnityCsReference Runtime/Jobs/Managed/IJob.cs).
    /// Run executes on the calling thread at once, with the same container checks as Schedule (Temp memory allowed).
    /// </summary>
    public static class IJobExtensions
    {
        public static JobHandle Schedule<T>(this T jobData, JobHandle dependsOn = default) where T : struct, IJob
        {
            JobScheduler.CheckMainThread(); // before renting: the record pools are the main thread's
            return JobScheduler.Schedule(SingleJobRecord<T>.Rent(jobData), dependsOn, false);
        }

        public static void Run<T>(this T jobData) where T : struct, IJob
        {
#if ENABLE_UNITY_COLLECTIONS_CHECKS
            JobScheduler.CheckMainThread();
            JobScheduler.Schedule(SingleJobRecord<T>.Rent(jobData), default, true).Complete();
#else
            jobData.Execute();
#endif
        }
    }

    /// <summary>Schedule and Run for <see cref="IJobParallelFor"/> (Unity.Jobs.IJobParallelForExtensions, Runtime/Jobs/Managed/IJobParallelFor.cs).</summary>
    public static class IJobParallelForExtensions
    {
        public static JobHandle Schedule<T>(this T jobData, int arrayLength, int innerloopBatchCount, JobHandle dependsOn = default)
            where T : struct, IJobParallelFor
        {
            JobScheduler.CheckMainThread();
            return JobScheduler.Schedule(ParallelForJobRecord<T>.Rent(jobData, arrayLength, innerloopBatchCount), dependsOn, false);
        }

        public static void Run<T>(this T jobData, int arrayLength) where T : struct, IJobParallelFor
        {
#if ENABLE_UNITY_COLLECTIONS_CHECKS
            JobScheduler.CheckMainThread();
            var record = ParallelForJobRecord<T>.Rent(jobData, arrayLength, arrayLength);
            JobScheduler.Schedule(record, default, true).Complete();
#else
            for (int i = 0; i < arrayLength; i++) jobData.Execute(i);
#endif
        }
    }

    /// <summary>Schedule, ScheduleParallel and Run for <see cref="IJobFor"/> (Unity.Jobs.IJobForExtensions, Runtime/Jobs/Managed/IJobFor.cs).</summary>
    public static class IJobForExtensions
    {
        public static JobHandle Schedule<T>(this T jobData, int arrayLength, JobHandle dependency) where T : struct, IJobFor
        {
            JobScheduler.CheckMainThread();
            return JobScheduler.Schedule(ForJobRecord<T>.Rent(jobData, arrayLength, arrayLength, false), dependency, false);
        }

        public static JobHandle ScheduleParallel<T>(this T jobData, int arrayLength, int innerloopBatchCount, JobHandle dependency)
            where T : struct, IJobFor
        {
            JobScheduler.CheckMainThread();
            return JobScheduler.Schedule(ForJobRecord<T>.Rent(jobData, arrayLength, innerloopBatchCount, true), dependency, false);
        }

        public static void Run<T>(this T jobData, int arrayLength) where T : struct, IJobFor
        {
#if ENABLE_UNITY_COLLECTIONS_CHECKS
            JobScheduler.CheckMainThread();
            JobScheduler.Schedule(ForJobRecord<T>.Rent(jobData, arrayLength, arrayLength, false), default, true).Complete();
#else
            for (int i = 0; i < arrayLength; i++) jobData.Execute(i);
#endif
        }
    }
}
