using System;

namespace Unity.Collections
{
    /// <summary>The job only reads this container (Unity.Collections.ReadOnlyAttribute).</summary>
    [AttributeUsage(AttributeTargets.Field | AttributeTargets.Parameter)]
    public sealed class ReadOnlyAttribute : Attribute { }

    /// <summary>The job only writes this container (Unity.Collections.WriteOnlyAttribute).</summary>
    [AttributeUsage(AttributeTargets.Field)]
    public sealed class WriteOnlyAttribute : Attribute { }

    /// <summary>The job may write this container outside its own index range (Unity.Collections.NativeDisableParallelForRestrictionAttribute).</summary>
    [AttributeUsage(AttributeTargets.Field)]
    public sealed class NativeDisableParallelForRestrictionAttribute : Attribute { }

    /// <summary>The container is disposed when the job completes (Unity.Collections.DeallocateOnJobCompletionAttribute).</summary>
    [AttributeUsage(AttributeTargets.Field)]
    public sealed class DeallocateOnJobCompletionAttribute : Attribute { }
}
