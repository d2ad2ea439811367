using System;
using Unity.Collections.LowLevel.Unsafe;

namespace Unity.Jobs
{
    /// <summary>
    /// Harness-only: one scheduled job (or combined dependency), pooled per job type. A <see cref="JobHandle"/> names a
    /// record and the record's version; completing the handle syncs the record, which then goes back to its pool with
    /// a new version, so older handles read as complete.
    /// </summary>
    abstract class JobRecord
    {
        internal int Version = 1;
        internal long Sequence;
        internal bool Executed;
        internal Exception Error;
        internal int Mark;
        internal bool IsRun;

        internal JobHandle[] Dependencies = new JobHandle[1];
        internal int DependencyCount;

        internal SafetyNode[] Nodes = new SafetyNode[4];
        internal int[] FieldIndices = new int[4];
        internal int AccessCount;

        // Once the record is kicked, see JobGraph.
        internal int Units;               // units of work
        internal int UnitsClaimed;        // handed out (under JobGraph's lock, or by the thread that readied it)
        internal int UnitsLeft;           // not yet finished (Interlocked)
        internal int Pending;             // dependencies not yet finished, plus the kick's hold (Interlocked)
        internal bool Closed;             // finished: no dependent may be added (under the record's lock)
        internal JobRecord[] Dependents = new JobRecord[2]; // under the record's lock until Closed, then its finisher's
        internal int DependentCount;
        internal Exception JobError;      // the first exception the job threw, logged on the main thread
        internal int HelpWalk;            // equal to the main thread's walk in Complete: a job that one waits for (main thread)
        internal JobHandle[] FencedBy = new JobHandle[0]; // kicked transform jobs it waits for besides Dependencies (main thread)
        internal int FenceCount;

        internal abstract string Name { get; }
        internal abstract JobField[] Fields { get; }

        /// <summary>Why the job type cannot be scheduled (a reference-type field), or null.</summary>
        internal virtual string TypeError => null;

        /// <summary>Runs the whole job on the calling thread (Run); a kicked job runs by units, <see cref="ExecuteUnit"/>.</summary>
        internal abstract void Execute();

        /// <summary>
        /// The units of work any thread may take when the job runs in a dependency graph (<see cref="JobGraph"/>): 1 for
        /// an IJob or IJobFor.Schedule, the batch count of a parallel job, 0 for a record with no work.
        /// </summary>
        internal virtual int UnitCount => 1;

        /// <summary>Runs unit <paramref name="unit"/> of <see cref="UnitCount"/> (the whole job for a one-unit record).</summary>
        internal virtual void ExecuteUnit(int unit) => Execute();

        internal void AddDependent(JobRecord dependent)
        {
            if (DependentCount == Dependents.Length) Array.Resize(ref Dependents, DependentCount * 2);
            Dependents[DependentCount++] = dependent;
        }

        /// <summary>Calls <see cref="RegisterAccess"/> for every container field of the job data.</summary>
        internal virtual void RegisterFields() { }

        /// <summary>Releases the job's [DeallocateOnJobCompletion] containers.</summary>
        internal virtual void DeallocateContainers() { }

        internal abstract void ReturnToPool();

        internal void AddFence(JobRecord earlier)
        {
            if (FenceCount == FencedBy.Length) Array.Resize(ref FencedBy, Math.Max(2, FenceCount * 2));
            FencedBy[FenceCount++] = new JobHandle(earlier, earlier.Version);
        }

        internal void AddDependency(JobHandle handle)
        {
            if (handle.m_Record == null) return;
            if (DependencyCount == Dependencies.Length) Array.Resize(ref Dependencies, DependencyCount * 2);
            Dependencies[DependencyCount++] = handle;
        }

        /// <summary>
        /// Called at schedule time for the job's container field <paramref name="field"/> (its copy of the safety handle
        /// in this record's job data): checks it as Unity's scheduler does and gives the copy the job's access rights.
        /// </summary>
        internal void RegisterAccess(ref AtomicSafetyHandle handle, int field)
        {
            JobField info = Fields[field];
            SafetyNode node = handle.m_Node;
            if (node == null) throw new InvalidOperationException(SafetyMessages.Unassigned("Unity.Collections.NativeArray`1", info.Name));
            if (node.Released) throw new InvalidOperationException(SafetyMessages.DeallocatedAtSchedule(node.TypeName, info.Name));
            if (node.Allocator == SafetyNode.TempAllocator && !IsRun) throw new InvalidOperationException(SafetyMessages.Temp(node.TypeName, info.Name));
            if (node.Writer != null && !ReferenceEquals(node.Writer, this) && !JobScheduler.DependsOn(this, node.Writer))
                throw new InvalidOperationException(SafetyMessages.Conflict(node.Writer, node.WriterField, true, node.TypeName, this, info.Name, info.Writes));
            if (info.Writes)
                for (int r = 0; r < node.ReaderCount; r++)
                    if (!ReferenceEquals(node.Readers[r], this) && !JobScheduler.DependsOn(this, node.Readers[r]))
                        throw new InvalidOperationException(SafetyMessages.Conflict(node.Readers[r], node.ReaderFields[r], false, node.TypeName, this, info.Name, true));
            if (AccessCount == Nodes.Length)
            {
                Array.Resize(ref Nodes, AccessCount * 2);
                Array.Resize(ref FieldIndices, AccessCount * 2);
            }
            Nodes[AccessCount] = node;
            FieldIndices[AccessCount++] = field;
            handle.m_Flags = AtomicSafetyHandle.InJob | (info.Reads ? AtomicSafetyHandle.CanRead : 0) | (info.Writes ? AtomicSafetyHandle.CanWrite : 0);
        }

        /// <summary>After every field passed its checks: the containers now record this job as their writer or a reader.</summary>
        internal void CommitAccesses()
        {
            for (int a = 0; a < AccessCount; a++)
            {
                SafetyNode node = Nodes[a];
                JobField info = Fields[FieldIndices[a]];
                if (info.Writes)
                {
                    node.Writer = this;
                    node.WriterField = info.Name;
                    while (node.ReaderCount > 0) node.RemoveReaderAt(node.ReaderCount - 1); // all of them are dependencies
                }
                else
                {
                    for (int r = node.ReaderCount - 1; r >= 0; r--)
                        if (JobScheduler.DependsOn(this, node.Readers[r])) node.RemoveReaderAt(r); // implied by this one
                    node.AddReader(this, info.Name);
                }
            }
        }

        /// <summary>The job was completed: its containers no longer name it, and it goes back to its pool.</summary>
        internal void Sync()
        {
            for (int a = 0; a < AccessCount; a++) { Nodes[a].Forget(this); Nodes[a] = null; }
            AccessCount = 0;
            for (int d = 0; d < DependencyCount; d++) Dependencies[d] = default;
            DependencyCount = 0;
            for (int f = 0; f < FenceCount; f++) FencedBy[f] = default;
            FenceCount = 0;
            Executed = false;
            Closed = false;
            Error = null;
            JobError = null;
            IsRun = false;
            Version++;
            ReturnToPool();
        }
    }

    /// <summary>A record holding a copy of the job struct T, as Unity copies the job data at Schedule.</summary>
    abstract class JobRecord<T> : JobRecord where T : struct
    {
        internal T Data;
        internal override string Name => JobReflection<T>.Name;
        internal override JobField[] Fields => JobReflection<T>.Fields;
        internal override string TypeError => JobReflection<T>.TypeError;

        internal override void RegisterFields() => JobReflection<T>.Register(ref Data, this);
        internal override void DeallocateContainers() => JobReflection<T>.DeallocateAfterRun?.Invoke(ref Data, this);
    }

    /// <summary>CombineDependencies: a record with no work that completes when its dependencies do.</summary>
    sealed class CombinedRecord : JobRecord
    {
        static readonly System.Collections.Generic.Stack<CombinedRecord> s_Pool = new System.Collections.Generic.Stack<CombinedRecord>();
        internal static CombinedRecord Rent() => s_Pool.Count > 0 ? s_Pool.Pop() : new CombinedRecord();
        internal override string Name => "CombineDependencies";
        internal override JobField[] Fields => Array.Empty<JobField>();
        internal override void Execute() { }
        internal override int UnitCount => 0;
        internal override void ReturnToPool() => s_Pool.Push(this);
    }
}
