using System.Runtime.CompilerServices;
using Unity.Collections;
using Unity.Mathematics;

namespace OpenPbd.Skinning
{
    /// <summary>
    /// Linear blend skinning (Magnenat-Thalmann et al. 1988; the thesis' v_i = sum_j w_ij T_j v_i) with handle transforms
    /// T_j = [R_j | x_j] [I | -X_j] (bind pose: at the particle's rest position X_j, unrotated):
    /// <code>
    /// v' = sum_j w_j (R_j (v - X_j) + x_j),   n' = normalize(sum_j w_j R_j n)
    /// </code>
    /// A rigid motion of every handle (R_j = Q, x_j = Q X_j + t) gives v' = Q v + t and n' = Q n exactly.
    /// </summary>
    public static class LinearBlendSkinning
    {
        /// <summary>Skins one vertex and its normal (a zero blended normal keeps the rest normal).</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static void SkinVertex(in SkinInfluence influence, float3 restVertex, float3 restNormal,
            [ReadOnly] NativeArray<quaternion> rotations, [ReadOnly] NativeArray<float3> translations, [ReadOnly] NativeArray<float3> restPositions,
            out float3 vertex, out float3 normal)
        {
            vertex = float3.zero;
            normal = float3.zero;
            for (int k = 0; k < SkinBinding.MaxInfluences; k++)
            {
                float w = influence.Weights[k];
                if (w == 0f) continue;
                int j = influence.Handles[k];
                quaternion r = rotations[j];
                vertex += w * (math.rotate(r, restVertex - restPositions[j]) + translations[j]);
                normal += w * math.rotate(r, restNormal);
            }
            normal = math.normalizesafe(normal, restNormal);
        }
    }
}
