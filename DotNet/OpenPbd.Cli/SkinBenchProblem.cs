using System;
using System.Collections.Generic;
using OpenPbd.IO;
using OpenPbd.Lattice;
using Unity.Collections;
using Unity.Mathematics;

namespace OpenPbd.Cli
{
    /// <summary>
    /// The skinning benchmark: a 2 x 1 x 1 m box filled at 0.1 m (20 x 10 x 10 = 2000 particles) and a 100k-vertex skin
    /// (each face a 129 x 129 vertex grid), bent by a frame-dependent twist so that handle rotations change a little per
    /// frame, as in a simulation.
    /// </summary>
    public static class SkinBenchProblem
    {
        public const int FaceGrid = 129;
        static readonly float3 Size = new float3(2f, 1f, 1f);

        /// <summary>The lattice of the box (its particles and sticks).</summary>
        public static ParticleConfig Lattice()
        {
            var corners = new List<float3>();
            for (int i = 0; i < 8; i++) corners.Add((new float3(i & 1, (i >> 1) & 1, (i >> 2) & 1) - 0.5f) * Size);
            var triangles = new List<int3>
            {
                new int3(0, 2, 3), new int3(0, 3, 1), new int3(4, 5, 7), new int3(4, 7, 6),
                new int3(0, 1, 5), new int3(0, 5, 4), new int3(2, 6, 7), new int3(2, 7, 3),
                new int3(0, 4, 6), new int3(0, 6, 2), new int3(1, 3, 7), new int3(1, 7, 5),
            };
            return MeshLattice.Build(corners, triangles, new LatticeSettings { Spacing = 0.1f, Density = 1000f });
        }

        /// <summary>The box's surface as 6 x 129^2 = 99 846 vertices with their face normals.</summary>
        public static (float3[] vertices, float3[] normals) Surface()
        {
            var vertices = new List<float3>();
            var normals = new List<float3>();
            for (int axis = 0; axis < 3; axis++)
                for (int side = -1; side <= 1; side += 2)
                    for (int i = 0; i < FaceGrid; i++)
                        for (int j = 0; j < FaceGrid; j++)
                        {
                            float3 p = float3.zero, n = float3.zero;
                            p[axis] = 0.5f * side;
                            n[axis] = side;
                            p[(axis + 1) % 3] = (float)i / (FaceGrid - 1) - 0.5f;
                            p[(axis + 2) % 3] = (float)j / (FaceGrid - 1) - 0.5f;
                            vertices.Add(p * Size);
                            normals.Add(n);
                        }
            return (vertices.ToArray(), normals.ToArray());
        }

        /// <summary>Frame <paramref name="frame"/>'s pose: the rest positions twisted about x by up to 0.5 rad, swaying with time.</summary>
        public static void Pose(NativeArray<float3> rest, NativeArray<float3> positions, int frame)
        {
            float amplitude = 0.5f * math.sin(frame * 0.05f);
            for (int i = 0; i < rest.Length; i++)
            {
                float3 x = rest[i];
                positions[i] = math.rotate(quaternion.RotateX(amplitude * x.x / Size.x), x);
            }
        }

    }
}
