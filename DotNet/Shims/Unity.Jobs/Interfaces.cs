namespace Unity.Jobs
{
    /// <summary>A job that runs once (UnityEngine.CoreModule's Unity.Jobs.IJob).</summary>
    public interface IJob { void Execute(); }

    /// <summary>A job whose Execute(index) runs once per index, in parallel batches (Unity.Jobs.IJobParallelFor).</summary>
    public interface IJobParallelFor { void Execute(int index); }

    /// <summary>A job whose Execute(index) runs once per index, scheduled sequentially or in parallel (Unity.Jobs.IJobFor).</summary>
    public interface IJobFor { void Execute(int index); }
}
