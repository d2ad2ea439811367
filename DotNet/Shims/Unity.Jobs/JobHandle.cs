namespace Unity.Jobs
{
    /// <summary>
    /// Shim of Unity.Jobs.JobHandle (UnityCsReference Runtime/Jobs/ScriptBindings/JobHandle.bindings.cs): names a
    /// scheduled job. A default handle is complete. Jobs start when kicked (ScheduleBatchedJobs, Complete or IsCompleted),
    /// see <see cref="JobScheduler"/>. Complete waits for the job and its dependencies and makes their containers usable on
    /// the main thread again; a scheduled job's exception is logged, a Run job's rethrown.
    /// </summary>
    public struct JobHandle
    {
        internal JobRecord m_Record;
        internal int m_Version;

        internal JobHandle(JobRecord record, int version) { m_Record = record; m_Version = version; }

        /// <summary>Whether the job has run. As in Unity, its containers stay locked until Complete is called.</summary>
        public bool IsCompleted => JobScheduler.IsCompleted(this);

        public void Complete() => JobScheduler.Complete(this);

        /// <summary>Starts every scheduled job on the worker threads and returns at once; with no worker they wait for a Complete (see JobScheduler).</summary>
        public static void ScheduleBatchedJobs() => JobScheduler.Kick();

        public static void CompleteAll(ref JobHandle job0, ref JobHandle job1)
        {
            job0.Complete();
            job1.Complete();
            job0 = default;
            job1 = default;
        }

        public static void CompleteAll(ref JobHandle job0, ref JobHandle job1, ref JobHandle job2)
        {
            job0.Complete();
            job1.Complete();
            job2.Complete();
            job0 = default;
            job1 = default;
            job2 = default;
        }

        public static JobHandle CombineDependencies(JobHandle job0, JobHandle job1) => JobScheduler.Combine(job0, job1, default);

        public static JobHandle CombineDependencies(JobHandle job0, JobHandle job1, JobHandle job2) => JobScheduler.Combine(job0, job1, job2);

        /// <summary>Whether completing <paramref name="jobHandle"/> completes <paramref name="dependsOn"/>, or dependsOn is already synced.</summary>
        public static bool CheckFenceIsDependencyOrDidSyncFence(JobHandle jobHandle, JobHandle dependsOn) =>
            JobScheduler.IsDependencyOrSynced(jobHandle, dependsOn);
    }
}
