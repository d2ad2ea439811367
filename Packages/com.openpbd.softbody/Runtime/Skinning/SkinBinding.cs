using System;
using System.Collections.Generic;
using Unity.Mathematics;

namespace OpenPbd.Skinning
{
    /// <summary>
    /// Binds mesh vertices to particles (the thesis' Skin::BuildSkinnedMeshFromPoints): one handle per particle, and for each
    /// vertex its K (at most 4, Unity's bones per vertex) nearest particles, found with a uniform grid, weighted
    /// <code>w_j = max(0, 1 / d_j^2 - 1 / d_(K+1)^2),  normalised to sum 1</code>
    /// Inverse-square falloff makes a vertex on a particle follow it (weight ~1); subtracting the (K+1)-th neighbour's term
    /// brings the last weight to 0 where the neighbour set changes, so weights vary continuously over the mesh.
    /// </summary>
    public static class SkinBinding
    {
        public const int MaxInfluences = 4;

        /// <summary>
        /// Binds <paramref name="vertices"/> to the particles at rest positions <paramref name="particles"/> with up to
        /// <paramref name="k"/> influences each; <paramref name="progress"/> (optional) receives 0..1 as it goes.
        /// </summary>
        public static SkinInfluence[] Bind(IReadOnlyList<float3> vertices, IReadOnlyList<float3> particles, int k = MaxInfluences, Action<float> progress = null)
        {
            if (vertices == null) throw new ArgumentNullException(nameof(vertices));
            if (particles == null || particles.Count == 0) throw new ArgumentException("binding needs at least one particle", nameof(particles));
            if (k < 1 || k > MaxInfluences) throw new ArgumentException($"k must be in [1, {MaxInfluences}], got {k}", nameof(k));
            var grid = new PointGrid(particles);
            int want = math.min(k + 1, particles.Count);
            var result = new SkinInfluence[vertices.Count];
            var nearest = new int[want];
            var distances = new float[want];
            for (int v = 0; v < vertices.Count; v++)
            {
                OpenPbd.Check.Finite(vertices[v], $"vertices[{v}]");
                int found = grid.Nearest(vertices[v], want, nearest, distances);
                result[v] = Weigh(nearest, distances, found, math.min(k, found), found > k);
                if (progress != null && (v & 4095) == 0) progress((float)v / vertices.Count);
            }
            progress?.Invoke(1f);
            return result;
        }

        static SkinInfluence Weigh(int[] nearest, float[] distances, int found, int used, bool hasCutoff)
        {
            var influences = new SkinInfluence { Handles = new int4(nearest[0]) };
            float cutoff = hasCutoff ? 1f / (distances[used] * distances[used] + 1e-12f) : 0f;
            float total = 0f;
            for (int j = 0; j < used; j++)
            {
                float w = math.max(0f, 1f / (distances[j] * distances[j] + 1e-12f) - cutoff);
                influences.Handles[j] = nearest[j];
                influences.Weights[j] = w;
                total += w;
            }
            if (total > 0f) influences.Weights /= total;
            else influences.Weights = new float4(1f, 0f, 0f, 0f); // equidistant neighbours: the nearest one
            return influences;
        }
    }
}
