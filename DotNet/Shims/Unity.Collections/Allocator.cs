namespace Unity.Collections
{
    /// <summary>Lifetime class of a native allocation (Unity.Collections.Allocator).</summary>
    public enum Allocator { Invalid = 0, None = 1, Temp = 2, TempJob = 3, Persistent = 4, AudioKernel = 5, Domain = 6, FirstUserIndex = 64 }

    /// <summary>Whether a new NativeArray's memory is zeroed (Unity.Collections.NativeArrayOptions).</summary>
    public enum NativeArrayOptions { UninitializedMemory = 0, ClearMemory = 1 }
}
