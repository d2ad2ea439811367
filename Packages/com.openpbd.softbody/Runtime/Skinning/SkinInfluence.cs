using Unity.Mathematics;

namespace OpenPbd.Skinning
{
    /// <summary>
    /// The handles (particles) that move one mesh vertex and their weights: at most 4 (Unity's bones per vertex), sorted by
    /// weight, non-negative and summing to 1; unused slots have weight 0.
    /// </summary>
    public struct SkinInfluence
    {
        public int4 Handles;
        public float4 Weights;
    }
}
