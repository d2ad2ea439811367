using System.Collections.Generic;
using Unity.Mathematics;

namespace OpenPbd.Editor.Tests.Skinning
{
    /// <summary>Closed test meshes with outward winding and per-vertex normals.</summary>
    sealed class TestMesh
    {
        public readonly List<float3> Vertices = new List<float3>();
        public readonly List<float3> Normals = new List<float3>();
        public readonly List<int3> Triangles = new List<int3>();

        /// <summary>An axis-aligned box centred at <paramref name="center"/>, each face an n x n grid with its own vertices (split normals, as Unity's cube).</summary>
        public static TestMesh Box(float3 center, float3 size, int n)
        {
            var mesh = new TestMesh();
            for (int axis = 0; axis < 3; axis++)
                for (int side = -1; side <= 1; side += 2)
                {
                    float3 normal = float3.zero;
                    normal[axis] = side;
                    float3 u = float3.zero, v = float3.zero;
                    u[(axis + 1) % 3] = 1f;
                    v[(axis + 2) % 3] = 1f;
                    if (side < 0) { float3 swap = u; u = v; v = swap; } // keep u x v = normal
                    int start = mesh.Vertices.Count;
                    for (int i = 0; i <= n; i++)
                        for (int j = 0; j <= n; j++)
                        {
                            float3 local = normal * 0.5f + u * ((float)i / n - 0.5f) + v * ((float)j / n - 0.5f);
                            mesh.Vertices.Add(center + local * size);
                            mesh.Normals.Add(normal);
                        }
                    for (int i = 0; i < n; i++)
                        for (int j = 0; j < n; j++)
                        {
                            int a = start + i * (n + 1) + j, b = a + (n + 1), c = b + 1, d = a + 1;
                            mesh.Triangles.Add(new int3(a, b, c));
                            mesh.Triangles.Add(new int3(a, c, d));
                        }
                }
            return mesh;
        }

        /// <summary>A UV sphere with shared vertices: <paramref name="rings"/> latitude bands, <paramref name="segments"/> longitudes.</summary>
        public static TestMesh Sphere(float3 center, float radius, int rings, int segments)
        {
            var mesh = new TestMesh();
            mesh.Add(center, radius, new float3(0f, 1f, 0f));
            for (int r = 1; r < rings; r++)
            {
                float theta = math.PI * r / rings;
                for (int s = 0; s < segments; s++)
                {
                    float phi = 2f * math.PI * s / segments;
                    mesh.Add(center, radius, new float3(math.sin(theta) * math.cos(phi), math.cos(theta), math.sin(theta) * math.sin(phi)));
                }
            }
            mesh.Add(center, radius, new float3(0f, -1f, 0f));
            int south = mesh.Vertices.Count - 1;
            int Ring(int r, int s) => 1 + (r - 1) * segments + (s % segments);
            for (int s = 0; s < segments; s++)
            {
                mesh.Triangles.Add(new int3(0, Ring(1, s + 1), Ring(1, s)));
                for (int r = 1; r < rings - 1; r++)
                {
                    mesh.Triangles.Add(new int3(Ring(r, s), Ring(r, s + 1), Ring(r + 1, s + 1)));
                    mesh.Triangles.Add(new int3(Ring(r, s), Ring(r + 1, s + 1), Ring(r + 1, s)));
                }
                mesh.Triangles.Add(new int3(south, Ring(rings - 1, s), Ring(rings - 1, s + 1)));
            }
            return mesh;
        }

        void Add(float3 center, float radius, float3 direction)
        {
            Vertices.Add(center + radius * direction);
            Normals.Add(direction);
        }
    }
}
