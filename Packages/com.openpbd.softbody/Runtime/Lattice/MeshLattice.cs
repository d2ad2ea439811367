using System;
using System.Collections.Generic;
using OpenPbd.Collision;
using OpenPbd.Dynamics;
using OpenPbd.IO;
using Unity.Mathematics;

namespace OpenPbd.Lattice
{
    /// <summary>
    /// A particle graph generated from a closed triangle mesh (the thesis' "generating a graph from a mesh"): a
    /// cell-centred cubic lattice of spacing s over the mesh's bounds (centred on them), one particle per cell whose centre
    /// is inside the mesh (ray parity, <see cref="MeshGeometry.IsInside"/>), and sticks to the 26 face, edge and corner
    /// neighbours (rest lengths s, s sqrt 2, s sqrt 3). Every particle weighs rho V / N, V the mesh's volume by the
    /// divergence theorem, so the body's mass is exactly rho V at any resolution. Vertices at the same position are welded
    /// first, so meshes with split normals or UV seams (a Unity cube's 24 vertices) count as closed.
    /// </summary>
    public static class MeshLattice
    {
        /// <summary>The largest number of lattice cells over the bounds (a spacing finer than this allows is an error).</summary>
        public const int MaxCells = 1 << 24;

        /// <summary>The 13 neighbour offsets with a positive first non-zero component (each stick once).</summary>
        static readonly int3[] s_Directions =
        {
            new int3(1, 0, 0), new int3(0, 1, 0), new int3(0, 0, 1),
            new int3(1, 1, 0), new int3(1, -1, 0), new int3(1, 0, 1), new int3(1, 0, -1), new int3(0, 1, 1), new int3(0, 1, -1),
            new int3(1, 1, 1), new int3(1, 1, -1), new int3(1, -1, 1), new int3(1, -1, -1),
        };

        /// <summary>Fills the closed mesh (<paramref name="vertices"/>, <paramref name="triangles"/>) with a particle graph.</summary>
        public static ParticleConfig Build(IReadOnlyList<float3> vertices, IReadOnlyList<int3> triangles, LatticeSettings settings)
        {
            if (vertices == null) throw new ArgumentNullException(nameof(vertices));
            if (triangles == null || triangles.Count == 0) throw new ArgumentException("the mesh has no triangles", nameof(triangles));
            Check.Positive(settings.Spacing, "settings.Spacing");
            Check.Positive(settings.Density, "settings.Density");
            Check.NonNegative(settings.Compliance, "settings.Compliance");
            Check.NonNegative(settings.Damping, "settings.Damping");
            var mesh = Weld(vertices, triangles);
            if (!mesh.IsClosed) throw new ArgumentException("the mesh is not closed (an edge without exactly two triangles): its inside is undefined", nameof(triangles));
            float volume = math.abs(Volume(mesh));
            if (!(volume > 0f)) throw new ArgumentException("the mesh encloses no volume", nameof(triangles));

            BvhNode root = mesh.Nodes[0]; // the bounds of every triangle
            float3 min = root.Min, max = root.Max;
            float s = settings.Spacing;
            float3 cellsF = math.max(math.ceil((max - min) / s - 1e-4f), 1f);
            if (cellsF.x * cellsF.y * cellsF.z > MaxCells)
                throw new ArgumentException($"spacing {s} gives {cellsF.x} x {cellsF.y} x {cellsF.z} cells, more than {MaxCells}", "settings.Spacing");
            var cells = (int3)cellsF;
            float3 origin = (min + max) * 0.5f - (float3)cells * (s * 0.5f) + s * 0.5f; // centre of cell (0,0,0)

            var inside = new bool[cells.x * cells.y * cells.z];
            var set = MeshSet.Create(new[] { mesh });
            try
            {
                for (int x = 0; x < cells.x; x++)
                    for (int y = 0; y < cells.y; y++)
                        for (int z = 0; z < cells.z; z++)
                            inside[Index(cells, new int3(x, y, z))] = MeshGeometry.IsInside(set, 0, origin + new float3(x, y, z) * s);
            }
            finally { set.Dispose(); }

            var config = new ParticleConfig { Solver = Solver.SolverSettings.Default };
            var particleOf = new int[inside.Length];
            for (int c = 0; c < inside.Length; c++)
            {
                int3 cell = Cell(cells, c);
                bool keep = inside[c] && (!settings.SurfaceOnly || OnSurface(inside, cells, cell));
                particleOf[c] = keep ? config.Particles.Count : -1;
                if (!keep) continue;
                config.ParticleIds.Add($"c{cell.x}_{cell.y}_{cell.z}");
                config.Particles.Add(new Particle { Position = origin + (float3)cell * s });
            }
            if (config.Particles.Count == 0)
                throw new ArgumentException($"no lattice cell centre lies inside the mesh at spacing {s}: use a smaller spacing", "settings.Spacing");
            float mass = settings.Density * volume / config.Particles.Count;
            for (int i = 0; i < config.Particles.Count; i++)
            {
                Particle p = config.Particles[i];
                p.Mass = mass;
                p.InverseMass = 1f / mass;
                config.Particles[i] = p;
            }
            for (int c = 0; c < inside.Length; c++)
            {
                if (particleOf[c] < 0) continue;
                int3 cell = Cell(cells, c);
                foreach (int3 d in s_Directions)
                {
                    int3 other = cell + d;
                    if (math.any(other < 0) || math.any(other >= cells)) continue;
                    int b = particleOf[Index(cells, other)];
                    if (b < 0) continue;
                    config.Sticks.Add(new Stick
                    {
                        A = particleOf[c], B = b, RestLength = s * math.length((float3)d),
                        Compliance = settings.Compliance, Damping = settings.Damping, Stiffness = 1f,
                        Kind = StickKind.Bilateral, Model = StickModel.Xpbd, Id = config.Sticks.Count,
                    });
                }
            }
            return config;
        }

        /// <summary>The signed volume of a closed mesh, sum over triangles of a . (b x c) / 6 (positive for outward winding).</summary>
        public static float Volume(CollisionMesh mesh)
        {
            double volume = 0;
            foreach (int3 t in mesh.Triangles)
                volume += math.dot(mesh.Vertices[t.x], math.cross(mesh.Vertices[t.y], mesh.Vertices[t.z]));
            return (float)(volume / 6.0);
        }

        static bool OnSurface(bool[] inside, int3 cells, int3 cell)
        {
            for (int x = -1; x <= 1; x++)
                for (int y = -1; y <= 1; y++)
                    for (int z = -1; z <= 1; z++)
                    {
                        int3 n = cell + new int3(x, y, z);
                        if (math.any(n < 0) || math.any(n >= cells) || !inside[Index(cells, n)]) return true;
                    }
            return false;
        }

        static int Index(int3 cells, int3 c) => (c.x * cells.y + c.y) * cells.z + c.z;
        static int3 Cell(int3 cells, int index) => new int3(index / (cells.y * cells.z), index / cells.z % cells.y, index % cells.z);

        /// <summary>The mesh with vertices closer than 1e-6 of its size merged into one.</summary>
        static CollisionMesh Weld(IReadOnlyList<float3> vertices, IReadOnlyList<int3> triangles)
        {
            float3 min = float.PositiveInfinity, max = float.NegativeInfinity;
            for (int i = 0; i < vertices.Count; i++)
            {
                Check.Finite(vertices[i], $"vertices[{i}]");
                min = math.min(min, vertices[i]);
                max = math.max(max, vertices[i]);
            }
            float quantum = math.max(math.cmax(max - min), 1e-30f) * 1e-6f;
            var index = new Dictionary<long, int>();
            var welded = new List<float3>();
            var remap = new int[vertices.Count];
            for (int i = 0; i < vertices.Count; i++)
            {
                var q = (int3)math.round((vertices[i] - min) / quantum);
                long key = ((long)q.x * 2000003L + q.y) * 2000003L + q.z;
                if (!index.TryGetValue(key, out int w))
                {
                    w = welded.Count;
                    index.Add(key, w);
                    welded.Add(vertices[i]);
                }
                remap[i] = w;
            }
            var tris = new List<int3>(triangles.Count);
            for (int t = 0; t < triangles.Count; t++)
            {
                int3 tri = triangles[t];
                if (math.any(tri < 0) || math.any(tri >= vertices.Count))
                    throw new ArgumentException($"triangles[{t}] = {tri} indexes outside the {vertices.Count} vertices", nameof(triangles));
                tris.Add(new int3(remap[tri.x], remap[tri.y], remap[tri.z]));
            }
            return new CollisionMesh(welded, tris);
        }
    }
}
