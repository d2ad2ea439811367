using System.Runtime.CompilerServices;
using Unity.Collections;
using Unity.Mathematics;

namespace OpenPbd.Skinning
{
    /// <summary>
    /// The deformation of a skin handle's stick neighbourhood, as in shape matching (Müller, Heidelberger, Teschner, Gross
    /// 2005, "Meshless Deformations Based on Shape Matching"):
    /// <code>
    /// A_i = sum_j w_j (x_j - x_i)(X_j - X_i)^T
    /// </code>
    /// over the stick neighbours j of particle i, x current and X rest positions. For a rigid motion x = Q X + t,
    /// A_i = Q C_i with C_i symmetric positive (semi)definite, so the rotation extracted from A_i is Q exactly.
    /// </summary>
    public static class HandleDeformation
    {
        /// <summary>sin of the smallest angle between two rest directions counted as not collinear (0.1 degree).</summary>
        public const float CollinearSine = 1.75e-3f;

        /// <summary>A_i of handle <paramref name="i"/> from its neighbours [start, end).</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float3x3 Matrix(int i, [ReadOnly] NativeArray<float3> positions, [ReadOnly] NativeArray<HandleNeighbour> neighbours, int start, int end)
        {
            float3 xi = positions[i];
            float3x3 a = float3x3.zero;
            for (int n = start; n < end; n++)
            {
                HandleNeighbour neighbour = neighbours[n];
                float3 d = positions[neighbour.Particle] - xi;
                float3 r = neighbour.WeightedRestOffset;
                a.c0 += d * r.x;
                a.c1 += d * r.y;
                a.c2 += d * r.z;
            }
            return a;
        }

        /// <summary>Updates handle i: its rotation (warm-started from its last one) and its translation x_i.</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static void Update(int i, [ReadOnly] NativeArray<float3> positions, [ReadOnly] NativeArray<HandleNeighbour> neighbours, int start, int end, ref quaternion rotation, out float3 translation)
        {
            translation = positions[i];
            RotationExtraction.Extract(Matrix(i, positions, neighbours, start, end), ref rotation);
        }

        /// <summary>Which <see cref="HandleFrame"/> the rest offsets of one handle's neighbours give.</summary>
        public static HandleFrame Classify(NativeArray<HandleNeighbour> neighbours, int start, int end)
        {
            if (end <= start) return HandleFrame.None;
            float3 first = math.normalize(neighbours[start].WeightedRestOffset);
            for (int n = start + 1; n < end; n++)
                if (math.length(math.cross(first, math.normalize(neighbours[n].WeightedRestOffset))) > CollinearSine)
                    return HandleFrame.Rotation;
            return HandleFrame.Axis;
        }
    }
}
