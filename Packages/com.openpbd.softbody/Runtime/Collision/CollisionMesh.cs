using System;
using System.Collections.Generic;
using Unity.Collections;
using Unity.Mathematics;

namespace OpenPbd.Collision
{
    /// <summary>A node of a mesh's bounding-volume hierarchy: leaves hold triangles [Start, Start + Count), inner nodes two children.</summary>
    public struct BvhNode
    {
        public float3 Min, Max;
        public int Left, Right;
        public int Start, Count;
        public bool IsLeaf => Left < 0;
    }

    /// <summary>
    /// A triangle mesh collider's data in its local frame: vertices, triangles ordered by a median-split bounding-volume
    /// hierarchy (leaves of up to 4 triangles), and whether it is closed (every edge shared by exactly two triangles), so
    /// that inside and outside are defined. Used by a <see cref="ColliderShape"/> of type Mesh through its MeshIndex.
    /// </summary>
    public sealed class CollisionMesh
    {
        public const int LeafSize = 4;

        public readonly float3[] Vertices;
        public readonly int3[] Triangles;
        public readonly BvhNode[] Nodes;
        public readonly bool IsClosed;

        public CollisionMesh(IReadOnlyList<float3> vertices, IReadOnlyList<int3> triangles)
        {
            if (vertices == null) throw new ArgumentNullException(nameof(vertices));
            if (triangles == null || triangles.Count == 0) throw new ArgumentException("a collision mesh needs triangles", nameof(triangles));
            Vertices = new float3[vertices.Count];
            for (int i = 0; i < vertices.Count; i++)
            {
                OpenPbd.Check.Finite(vertices[i], $"vertices[{i}]");
                Vertices[i] = vertices[i];
            }
            var tris = new List<int3>(triangles.Count);
            for (int i = 0; i < triangles.Count; i++)
            {
                int3 t = triangles[i];
                for (int k = 0; k < 3; k++) OpenPbd.Check.Index(t[k], Vertices.Length, $"triangles[{i}][{k}]");
                if (t.x == t.y || t.y == t.z || t.z == t.x) throw new ArgumentException($"triangles[{i}] repeats a vertex: {t}", $"triangles[{i}]");
                tris.Add(t);
            }
            var nodes = new List<BvhNode>();
            Build(tris, 0, tris.Count, nodes);
            Triangles = tris.ToArray();
            Nodes = nodes.ToArray();
            IsClosed = Closed(Triangles);
        }

        float3 Centroid(int3 t) => (Vertices[t.x] + Vertices[t.y] + Vertices[t.z]) / 3f;

        int Build(List<int3> tris, int start, int count, List<BvhNode> nodes)
        {
            float3 min = float.PositiveInfinity, max = float.NegativeInfinity, cmin = float.PositiveInfinity, cmax = float.NegativeInfinity;
            for (int i = start; i < start + count; i++)
            {
                int3 t = tris[i];
                for (int k = 0; k < 3; k++) { min = math.min(min, Vertices[t[k]]); max = math.max(max, Vertices[t[k]]); }
                float3 c = Centroid(t);
                cmin = math.min(cmin, c);
                cmax = math.max(cmax, c);
            }
            int index = nodes.Count;
            nodes.Add(new BvhNode { Min = min, Max = max, Left = -1, Right = -1, Start = start, Count = count });
            if (count <= LeafSize) return index;
            float3 extent = cmax - cmin;
            int axis = extent.x >= extent.y && extent.x >= extent.z ? 0 : extent.y >= extent.z ? 1 : 2;
            tris.Sort(start, count, Comparer<int3>.Create((a, b) => Centroid(a)[axis].CompareTo(Centroid(b)[axis])));
            int half = count / 2;
            int left = Build(tris, start, half, nodes);
            int right = Build(tris, start + half, count - half, nodes);
            var node = nodes[index];
            node.Left = left;
            node.Right = right;
            node.Count = 0;
            nodes[index] = node;
            return index;
        }

        static bool Closed(int3[] triangles)
        {
            var edges = new Dictionary<long, int>();
            foreach (var t in triangles)
                for (int k = 0; k < 3; k++)
                {
                    int a = t[k], b = t[(k + 1) % 3];
                    long key = ((long)math.min(a, b) << 32) | (uint)math.max(a, b);
                    edges[key] = edges.TryGetValue(key, out int n) ? n + 1 : 1;
                }
            foreach (var n in edges.Values) if (n != 2) return false;
            return true;
        }
    }

    /// <summary>What a mesh collider's geometry needs in a job: the meshes' data flattened into native arrays.</summary>
    public struct MeshInfo
    {
        public int VertexStart, TriangleStart, NodeStart;
        public bool IsClosed;
    }

    /// <summary>Every collision mesh of a solver, flattened (indices are absolute into the shared arrays).</summary>
    public struct MeshSet
    {
        [ReadOnly] public NativeArray<float3> Vertices;
        [ReadOnly] public NativeArray<int3> Triangles;
        [ReadOnly] public NativeArray<BvhNode> Nodes;
        [ReadOnly] public NativeArray<MeshInfo> Infos;

        public static MeshSet Create(IReadOnlyList<CollisionMesh> meshes)
        {
            int v = 0, t = 0, n = 0;
            foreach (var m in meshes) { v += m.Vertices.Length; t += m.Triangles.Length; n += m.Nodes.Length; }
            var set = new MeshSet
            {
                Vertices = new NativeArray<float3>(v, Allocator.Persistent),
                Triangles = new NativeArray<int3>(t, Allocator.Persistent),
                Nodes = new NativeArray<BvhNode>(n, Allocator.Persistent),
                Infos = new NativeArray<MeshInfo>(meshes.Count, Allocator.Persistent),
            };
            v = t = n = 0;
            for (int m = 0; m < meshes.Count; m++)
            {
                var mesh = meshes[m];
                set.Infos[m] = new MeshInfo { VertexStart = v, TriangleStart = t, NodeStart = n, IsClosed = mesh.IsClosed };
                for (int i = 0; i < mesh.Vertices.Length; i++) set.Vertices[v + i] = mesh.Vertices[i];
                for (int i = 0; i < mesh.Triangles.Length; i++) set.Triangles[t + i] = mesh.Triangles[i] + v;
                for (int i = 0; i < mesh.Nodes.Length; i++)
                {
                    var node = mesh.Nodes[i];
                    if (node.IsLeaf) node.Start += t;
                    else { node.Left += n; node.Right += n; }
                    set.Nodes[n + i] = node;
                }
                v += mesh.Vertices.Length;
                t += mesh.Triangles.Length;
                n += mesh.Nodes.Length;
            }
            return set;
        }

        public void Dispose()
        {
            if (Vertices.IsCreated) Vertices.Dispose();
            if (Triangles.IsCreated) Triangles.Dispose();
            if (Nodes.IsCreated) Nodes.Dispose();
            if (Infos.IsCreated) Infos.Dispose();
        }
    }
}
