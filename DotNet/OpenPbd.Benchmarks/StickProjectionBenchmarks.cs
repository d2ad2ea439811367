using System.Linq;
using BenchmarkDotNet.Attributes;
using BenchmarkDotNet.Columns;
using BenchmarkDotNet.Jobs;
using BenchmarkDotNet.Reports;
using BenchmarkDotNet.Running;
using OpenPbd.Cli;
using OpenPbd.Dynamics;
using OpenPbd.Solver;
using Unity.Jobs.LowLevel.Unsafe;

namespace OpenPbd.Benchmarks;

/// <summary>One stick sweep of each C-reference problem: sequential (natural order), colour batches on one and on all threads.</summary>
[Config(typeof(BenchConfig))]
public class StickProjectionBenchmarks
{
    [Params("chain 1000", "cloth 64x64", "cloth 512x512")]
    public string Problem { get; set; } = "";

    VerletParticleSystem m_System = null!;
    readonly StickSolver m_Solver = new();
    SubstepContext m_Context = new() { H = BenchProblems.H, InvH = 1f / BenchProblems.H, HPrevious = BenchProblems.H, Iterations = 1 };

    public static int Sticks(string problem) => problem switch { "chain 1000" => 999, "cloth 64x64" => 8064, _ => 523264 };

    [GlobalSetup(Targets = new[] { nameof(Sequential) })]
    public void SetupSequential() => Setup(SolverMode.Sequential, JobsUtility.JobWorkerCount);

    [GlobalSetup(Targets = new[] { nameof(ColoredOneThread) })]
    public void SetupColoredOne() => Setup(SolverMode.Colored, 0);

    [GlobalSetup(Targets = new[] { nameof(ColoredAllThreads) })]
    public void SetupColoredAll() => Setup(SolverMode.Colored, JobsUtility.JobWorkerMaximumCount);

    void Setup(SolverMode mode, int workers)
    {
        JobsUtility.JobWorkerCount = workers;
        m_System = Problem == "chain 1000" ? BenchProblems.Chain() : BenchProblems.Cloth(Problem == "cloth 64x64" ? 64 : 512);
        m_System.OrderSticks(mode);
        m_Context.Mode = mode;
    }

    [GlobalCleanup]
    public void Cleanup() => m_System.Dispose();

    [Benchmark] public void Sequential() => m_Solver.Schedule(m_System, m_Context, default).Complete();
    [Benchmark] public void ColoredOneThread() => m_Solver.Schedule(m_System, m_Context, default).Complete();
    [Benchmark] public void ColoredAllThreads() => m_Solver.Schedule(m_System, m_Context, default).Complete();
}

/// <summary>Median time divided by the problem's stick count.</summary>
public sealed class NsPerStickColumn : MedianColumn
{
    public NsPerStickColumn() : base("ns/stick", "median ns per stick projection") { }

    protected override string Value(BenchmarkDotNet.Running.BenchmarkCase benchmarkCase, double medianNs) =>
        (medianNs / StickProjectionBenchmarks.Sticks((string)Parameter(benchmarkCase, nameof(StickProjectionBenchmarks.Problem)))).ToString("F2");
}

public sealed class BenchConfig : FrameConfig
{
    public BenchConfig()
    {
        AddColumn(new NsPerStickColumn());
        AddColumn(StatisticColumn.Median);
    }
}

public static class Program
{
    public static void Main(string[] args) => BenchmarkSwitcher.FromAssembly(typeof(Program).Assembly).Run(args);
}
