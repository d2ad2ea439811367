using System.Threading.Tasks;

namespace Unity.Jobs
{
    /// <summary>
    /// Shim of Unity.Jobs.JobHandle: a scheduled job backed by a Task. A default handle is complete.
    /// Complete() waits and rethrows the job's exception, as Unity logs and rethrows job failures.
    /// </summary>
    public struct JobHandle
    {
        internal Task Task;

        internal JobHandle(Task task) { Task = task; }

        public bool IsCompleted => Task == null || Task.IsCompleted;

        public void Complete()
        {
            if (Task == null) return;
            Task.GetAwaiter().GetResult();
        }

        public static void ScheduleBatchedJobs() { }

        public static void CompleteAll(ref JobHandle job0, ref JobHandle job1) { job0.Complete(); job1.Complete(); }

        public static JobHandle CombineDependencies(JobHandle job0, JobHandle job1)
        {
            if (job0.Task == null) return job1;
            if (job1.Task == null) return job0;
            return new JobHandle(Task.WhenAll(job0.Task, job1.Task));
        }

        public static JobHandle CombineDependencies(JobHandle job0, JobHandle job1, JobHandle job2) =>
            CombineDependencies(CombineDependencies(job0, job1), job2);

        public static bool CheckFenceIsDependencyOrDidSyncFence(JobHandle jobHandle, JobHandle dependsOn) => true;

        /// <summary>Starts <paramref name="work"/> once <paramref name="dependsOn"/> has finished.</summary>
        internal static JobHandle After(JobHandle dependsOn, System.Action work)
        {
            Task start = dependsOn.Task ?? Task.CompletedTask;
            return new JobHandle(start.ContinueWith(t => { t.GetAwaiter().GetResult(); work(); },
                TaskContinuationOptions.DenyChildAttach));
        }
    }
}
