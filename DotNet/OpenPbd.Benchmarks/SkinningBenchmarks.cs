using BenchmarkDotNet.Attributes;
using OpenPbd.Cli;
using OpenPbd.Skinning;
using Unity.Collections;
using Unity.Mathematics;

namespace OpenPbd.Benchmarks;

/// <summary>
/// Skinning on the CLI's problem (<see cref="SkinBenchProblem"/>: 2000 particles, 99 846 vertices): KNN binding, one
/// frame of handle updates (pose + rotation extraction, warm-started) and one CPU LBS pass.
/// </summary>
[Config(typeof(FrameConfig))]
public class SkinningBenchmarks
{
    float3[] m_Vertices = null!, m_Normals = null!;
    System.Collections.Generic.List<float3> m_Rest = null!;
    SkinHandles m_Handles = null!;
    SkinnedMesh m_Mesh = null!;
    NativeArray<float3> m_Positions;
    int m_Frame;

    [GlobalSetup]
    public void Setup()
    {
        var lattice = SkinBenchProblem.Lattice();
        (m_Vertices, m_Normals) = SkinBenchProblem.Surface();
        m_Rest = lattice.Particles.ConvertAll(p => p.Position);
        m_Handles = new SkinHandles(m_Rest, lattice.Sticks);
        m_Mesh = new SkinnedMesh(m_Vertices, m_Normals, m_Handles);
        m_Positions = new NativeArray<float3>(m_Handles.Count, Allocator.Persistent);
    }

    [GlobalCleanup]
    public void Cleanup()
    {
        m_Mesh.Dispose();
        m_Handles.Dispose();
        m_Positions.Dispose();
    }

    [Benchmark] public SkinInfluence[] Bind() => SkinBinding.Bind(m_Vertices, m_Rest);

    [Benchmark] public void Pose() => SkinBenchProblem.Pose(m_Handles.RestPositions, m_Positions, m_Frame++);

    [Benchmark]
    public void PoseAndUpdateHandles()
    {
        SkinBenchProblem.Pose(m_Handles.RestPositions, m_Positions, m_Frame++);
        m_Handles.Update(m_Positions);
    }

    [Benchmark] public void LinearBlendSkinning() => m_Mesh.Skin(m_Handles);
}

/// <summary>One rotation extraction of A = R S from a warm start 5 degrees off, by method and iteration cap.</summary>
[Config(typeof(FrameConfig))]
public class RotationExtractionBenchmarks
{
    [Params(true, false)] public bool Newton { get; set; }
    [Params(1, 2, 24)] public int Cap { get; set; }

    float3x3 m_A;
    quaternion m_Start;

    [GlobalSetup]
    public void Setup()
    {
        quaternion r = quaternion.Euler(new float3(0.4f, -1.1f, 2.3f));
        m_A = math.mul(new float3x3(r), new float3x3(1.7f, 0.2f, 0f, 0.2f, 0.6f, 0.1f, 0f, 0.1f, 1.1f));
        m_Start = math.mul(quaternion.AxisAngle(math.normalize(new float3(1f, 2f, 3f)), math.radians(5f)), r);
    }

    [Benchmark]
    public quaternion Extract()
    {
        quaternion q = m_Start;
        if (Newton) RotationExtraction.Extract(m_A, ref q, Cap);
        else RotationExtraction.ExtractFixedPoint(m_A, ref q, Cap);
        return q;
    }
}
