using System;

namespace Unity.Collections.LowLevel.Unsafe
{
    /// <summary>Allows a raw pointer field in a job struct (Unity.Collections.LowLevel.Unsafe.NativeDisableUnsafePtrRestrictionAttribute).</summary>
    [AttributeUsage(AttributeTargets.Field)]
    public sealed class NativeDisableUnsafePtrRestrictionAttribute : Attribute { }
}
