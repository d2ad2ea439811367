using BenchmarkDotNet.Attributes;
using BenchmarkDotNet.Jobs;
using OpenPbd.Cli;
using OpenPbd.Collision;
using OpenPbd.Solver;
using Unity.Mathematics;

namespace OpenPbd.Benchmarks;

/// <summary>
/// One 60 Hz frame (10 substeps) of an 8^3 jelly cube resting on a plane, with the plane alone or with 1000 distant
/// sphere colliders besides: the broad phase should make the second cost (almost) the same.
/// </summary>
[Config(typeof(FrameConfig))]
public class CollisionBenchmarks
{
    /// <summary>0: no collision solver at all (the baseline the contact cost is measured against).</summary>
    [Params(0, 1, 1001)]
    public int Colliders { get; set; }

    SoftbodySimulation m_Simulation = null!;
    CollisionSolver? m_Collisions;

    [GlobalSetup]
    public void Setup()
    {
        m_Simulation = new SoftbodySimulation(BenchProblems.Jelly(8), SolverSettings.Default);
        if (Colliders > 0)
        {
            m_Collisions = new CollisionSolver(BenchProblems.GroundAndDistantSpheres(Colliders - 1), CollisionSettings.Default);
            m_Simulation.AddConstraintSolver(m_Collisions);
        }
        for (int f = 0; f < 60; f++) m_Simulation.Step(); // settle into resting contact
    }

    [GlobalCleanup]
    public void Cleanup()
    {
        m_Simulation.Dispose();
        m_Collisions?.Dispose();
    }

    [Benchmark] public void Frame() => m_Simulation.Step();
}

public class FrameConfig : BenchmarkDotNet.Configs.ManualConfig
{
    public FrameConfig()
    {
        AddJob(BenchmarkDotNet.Jobs.Job.Default
            .WithToolchain(BenchmarkDotNet.Toolchains.InProcess.Emit.InProcessEmitToolchain.Instance)
            .WithWarmupCount(3).WithIterationCount(10));
        WithOptions(BenchmarkDotNet.Configs.ConfigOptions.DisableOptimizationsValidator);
    }
}
