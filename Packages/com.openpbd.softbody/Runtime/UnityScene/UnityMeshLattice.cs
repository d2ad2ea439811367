using System;
using System.Collections.Generic;
using OpenPbd.IO;
using OpenPbd.Lattice;
using Unity.Mathematics;
using UnityEngine;

namespace OpenPbd.UnityScene
{
    /// <summary>Fills a Unity Mesh, placed by a Transform's matrix, with a particle lattice (<see cref="MeshLattice"/>) in world space.</summary>
    public static class UnityMeshLattice
    {
        /// <summary>The lattice of <paramref name="mesh"/> with its vertices taken through <paramref name="localToWorld"/>.</summary>
        public static ParticleConfig Build(Mesh mesh, Matrix4x4 localToWorld, LatticeSettings settings)
        {
            if (mesh == null) throw new ArgumentNullException(nameof(mesh));
            Vector3[] local = mesh.vertices;
            int[] indices = mesh.triangles;
            var vertices = new List<float3>(local.Length);
            foreach (Vector3 v in local)
            {
                Vector3 w = localToWorld.MultiplyPoint3x4(v);
                vertices.Add(new float3(w.x, w.y, w.z));
            }
            var triangles = new List<int3>(indices.Length / 3);
            for (int t = 0; t + 2 < indices.Length; t += 3) triangles.Add(new int3(indices[t], indices[t + 1], indices[t + 2]));
            return MeshLattice.Build(vertices, triangles, settings);
        }
    }
}
