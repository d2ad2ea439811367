using System;
using System.Collections.Generic;
using Unity.Collections;
using Unity.Jobs;
using Unity.Mathematics;

namespace OpenPbd.Skinning
{
    /// <summary>
    /// A mesh bound to skin handles and skinned on the CPU (for the CLI, tests and platforms without GPU skinning): the
    /// rest vertices and normals, each vertex's <see cref="SkinInfluence"/> (<see cref="SkinBinding.Bind"/>), and the
    /// skinned vertices and normals of the last <see cref="Skin"/>.
    /// </summary>
    public sealed class SkinnedMesh : IDisposable
    {
        public const int InnerLoopBatchCount = 256;

        public NativeArray<float3> RestVertices;
        public NativeArray<float3> RestNormals;
        public NativeArray<SkinInfluence> Influences;
        public NativeArray<float3> Vertices;
        public NativeArray<float3> Normals;

        /// <summary>
        /// Binds <paramref name="vertices"/> (and their <paramref name="normals"/>, same count) to the handles' rest
        /// positions with up to <paramref name="influences"/> handles per vertex; <paramref name="progress"/> receives 0..1.
        /// </summary>
        public SkinnedMesh(IReadOnlyList<float3> vertices, IReadOnlyList<float3> normals, SkinHandles handles, int influences = SkinBinding.MaxInfluences, Action<float> progress = null)
        {
            if (vertices == null) throw new ArgumentNullException(nameof(vertices));
            if (normals == null) throw new ArgumentNullException(nameof(normals));
            if (handles == null) throw new ArgumentNullException(nameof(handles));
            if (normals.Count != vertices.Count) throw new ArgumentException($"normals has {normals.Count} entries, vertices {vertices.Count}", nameof(normals));
            for (int i = 0; i < normals.Count; i++) Check.Finite(normals[i], $"normals[{i}]");
            SkinInfluence[] bound = SkinBinding.Bind(vertices, handles.RestPositions.ToArray(), influences, progress);
            int n = vertices.Count;
            RestVertices = new NativeArray<float3>(n, Allocator.Persistent);
            RestNormals = new NativeArray<float3>(n, Allocator.Persistent);
            Influences = new NativeArray<SkinInfluence>(bound, Allocator.Persistent);
            Vertices = new NativeArray<float3>(n, Allocator.Persistent);
            Normals = new NativeArray<float3>(n, Allocator.Persistent);
            for (int i = 0; i < n; i++)
            {
                RestVertices[i] = vertices[i];
                RestNormals[i] = normals[i];
                Vertices[i] = vertices[i];
                Normals[i] = normals[i];
            }
        }

        public int VertexCount => RestVertices.Length;

        /// <summary>Schedules CPU linear blend skinning of every vertex by the current state of <paramref name="handles"/>.</summary>
        public JobHandle Schedule(SkinHandles handles, JobHandle dependsOn = default)
        {
            if (handles == null) throw new ArgumentNullException(nameof(handles));
            var job = new LinearBlendSkinningJob
            {
                Influences = Influences,
                RestVertices = RestVertices,
                RestNormals = RestNormals,
                Rotations = handles.Rotations,
                Translations = handles.Translations,
                RestPositions = handles.RestPositions,
                Vertices = Vertices,
                Normals = Normals,
            };
            return IJobParallelForExtensions.Schedule(job, VertexCount, InnerLoopBatchCount, dependsOn);
        }

        /// <summary>Skins every vertex now.</summary>
        public void Skin(SkinHandles handles) => Schedule(handles).Complete();

        public void Dispose()
        {
            if (RestVertices.IsCreated) RestVertices.Dispose();
            if (RestNormals.IsCreated) RestNormals.Dispose();
            if (Influences.IsCreated) Influences.Dispose();
            if (Vertices.IsCreated) Vertices.Dispose();
            if (Normals.IsCreated) Normals.Dispose();
        }
    }
}
