using System;

namespace Unity.Burst
{
    /// <summary>Floating-point mode Burst compiles with (Unity.Burst.FloatMode).</summary>
    public enum FloatMode { Default = 0, Strict = 1, Deterministic = 2, Fast = 3 }

    /// <summary>Precision of transcendental functions Burst compiles with (Unity.Burst.FloatPrecision).</summary>
    public enum FloatPrecision { Standard = 0, High = 1, Medium = 2, Low = 3 }

    /// <summary>Optimisation goal (Unity.Burst.OptimizeFor).</summary>
    public enum OptimizeFor { Default = 0, Performance = 1, Size = 2, FastCompilation = 3, Balanced = 4 }

    /// <summary>
    /// Shim of Unity.Burst.BurstCompileAttribute. Under .NET the attributed job runs as ordinary JIT-compiled C#:
    /// the attribute only carries the options so that the sources compile unchanged.
    /// </summary>
    [AttributeUsage(AttributeTargets.Class | AttributeTargets.Struct | AttributeTargets.Method | AttributeTargets.Assembly)]
    public class BurstCompileAttribute : Attribute
    {
        public BurstCompileAttribute() { }
        public BurstCompileAttribute(FloatPrecision floatPrecision, FloatMode floatMode) { FloatPrecision = floatPrecision; FloatMode = floatMode; }
        public FloatMode FloatMode { get; set; }
        public FloatPrecision FloatPrecision { get; set; }
        public bool CompileSynchronously { get; set; }
        public bool Debug { get; set; }
        public bool DisableSafetyChecks { get; set; }
        public bool DisableDirectCall { get; set; }
        public OptimizeFor OptimizeFor { get; set; }
    }

    /// <summary>Shim of Unity.Burst.NoAliasAttribute: an aliasing promise Burst uses for vectorisation.</summary>
    [AttributeUsage(AttributeTargets.Field | AttributeTargets.Parameter | AttributeTargets.ReturnValue | AttributeTargets.Struct | AttributeTargets.Method)]
    public class NoAliasAttribute : Attribute { }
}
