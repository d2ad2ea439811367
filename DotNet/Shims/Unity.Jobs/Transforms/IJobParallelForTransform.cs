using Unity.Jobs;

namespace UnityEngine.Jobs
{
    /// <summary>
    /// Shim of UnityEngine.Jobs.IJobParallelForTransform (UnityEngine.CoreModule; UnityCsReference 2022.3
    /// Runtime/Jobs/Managed/IJobParallelForTransform.cs): Execute(index, transform) once per Transform of a
    /// <see cref="TransformAccessArray"/>, index being the Transform's index in the array.
    /// </summary>
    public interface IJobParallelForTransform
    {
        void Execute(int index, TransformAccess transform);
    }

    /// <summary>
    /// Schedule and run for <see cref="IJobParallelForTransform"/> (UnityCsReference 2022.3
    /// Runtime/Jobs/Managed/IJobParallelForTransform.cs; the Scripting Reference for what the native scheduler does).
    /// <list type="bullet">
    /// <item><c>Schedule</c>: read-write. The valid Transforms (null and destroyed ones are skipped) are grouped by
    /// hierarchy root, "Transforms with a shared root object are always processed on the same thread": the shim takes the
    /// roots in order of first appearance in the array and each root's Transforms in array order, and cuts that sequence
    /// into at most <c>desiredJobCount</c> batches of whole hierarchies (when it is not positive,
    /// JobsUtility.JobWorkerCount + 1) of about equal size; the batches run on the workers and the completing thread.</item>
    /// <item><c>ScheduleReadOnly</c>: every entry in array order, in batches of <c>batchSize</c> taken by any thread;
    /// invalid entries are passed with <c>isValid</c> false, and the TransformAccess setters throw.</item>
    /// <item><c>RunReadOnly</c>: the same at once on the calling thread (Unity: ScheduleMode.Run).</item>
    /// </list>
    /// The order is taken at Schedule. As Unity's bindings do (PatchBufferMinMaxRanges(..., userIndex, 1)), each Execute
    /// may touch the restricted containers of the job only at its own index. Until the job is completed, main-thread
    /// access to the pose of a hierarchy it uses completes it first (see the Transform shim), as Unity's transform
    /// fences do; two transform jobs sharing a hierarchy, one of them writing it, run one after the other, in kick order
    /// (see JobGraph).
    /// </summary>
    public static class IJobParallelForTransformExtensions
    {
        public static JobHandle Schedule<T>(this T jobData, TransformAccessArray transforms, JobHandle dependsOn = new JobHandle())
            where T : struct, IJobParallelForTransform =>
            TransformJobRecord<T>.Schedule(ref jobData, transforms, false, 0, dependsOn, false);

        public static JobHandle ScheduleReadOnly<T>(this T jobData, TransformAccessArray transforms, int batchSize, JobHandle dependsOn = new JobHandle())
            where T : struct, IJobParallelForTransform =>
            TransformJobRecord<T>.Schedule(ref jobData, transforms, true, batchSize, dependsOn, false);

        public static void RunReadOnly<T>(this T jobData, TransformAccessArray transforms) where T : struct, IJobParallelForTransform =>
            TransformJobRecord<T>.Schedule(ref jobData, transforms, true, int.MaxValue, default, true).Complete();

        public static JobHandle ScheduleByRef<T>(ref this T jobData, TransformAccessArray transforms, JobHandle dependsOn = new JobHandle())
            where T : struct, IJobParallelForTransform =>
            TransformJobRecord<T>.Schedule(ref jobData, transforms, false, 0, dependsOn, false);

        public static JobHandle ScheduleReadOnlyByRef<T>(ref this T jobData, TransformAccessArray transforms, int batchSize, JobHandle dependsOn = new JobHandle())
            where T : struct, IJobParallelForTransform =>
            TransformJobRecord<T>.Schedule(ref jobData, transforms, true, batchSize, dependsOn, false);

        public static void RunReadOnlyByRef<T>(ref this T jobData, TransformAccessArray transforms) where T : struct, IJobParallelForTransform =>
            TransformJobRecord<T>.Schedule(ref jobData, transforms, true, int.MaxValue, default, true).Complete();

        /// <summary>Builds the job type's reflection data now rather than at its first Schedule.</summary>
        public static void EarlyJobInit<T>() where T : struct, IJobParallelForTransform => _ = JobReflection<T>.Name;
    }
}
