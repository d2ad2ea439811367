using Unity.Burst;
using Unity.Collections;
using Unity.Jobs;
using Unity.Mathematics;

namespace OpenPbd.Skinning
{
    /// <summary>Updates every skin handle from the particles (forwards to <see cref="HandleDeformation.Update"/>).</summary>
    [BurstCompile(FloatMode = FloatMode.Deterministic)]
    public struct HandleUpdateJob : IJobParallelFor
    {
        [ReadOnly] public NativeArray<float3> Positions;
        [ReadOnly] public NativeArray<int> NeighbourStarts;
        [ReadOnly] public NativeArray<HandleNeighbour> Neighbours;
        public NativeArray<quaternion> Rotations;
        [WriteOnly] public NativeArray<float3> Translations;

        public void Execute(int i)
        {
            quaternion q = Rotations[i];
            HandleDeformation.Update(i, Positions, Neighbours, NeighbourStarts[i], NeighbourStarts[i + 1], ref q, out float3 t);
            Rotations[i] = q;
            Translations[i] = t;
        }
    }

    /// <summary>CPU linear blend skinning of every vertex (forwards to <see cref="LinearBlendSkinning.SkinVertex"/>).</summary>
    [BurstCompile(FloatMode = FloatMode.Deterministic)]
    public struct LinearBlendSkinningJob : IJobParallelFor
    {
        [ReadOnly] public NativeArray<SkinInfluence> Influences;
        [ReadOnly] public NativeArray<float3> RestVertices;
        [ReadOnly] public NativeArray<float3> RestNormals;
        [ReadOnly] public NativeArray<quaternion> Rotations;
        [ReadOnly] public NativeArray<float3> Translations;
        [ReadOnly] public NativeArray<float3> RestPositions;
        [WriteOnly] public NativeArray<float3> Vertices;
        [WriteOnly] public NativeArray<float3> Normals;

        public void Execute(int v)
        {
            LinearBlendSkinning.SkinVertex(Influences[v], RestVertices[v], RestNormals[v], Rotations, Translations, RestPositions, out float3 x, out float3 n);
            Vertices[v] = x;
            Normals[v] = n;
        }
    }
}
