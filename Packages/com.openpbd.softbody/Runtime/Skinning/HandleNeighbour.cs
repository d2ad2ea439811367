using Unity.Mathematics;

namespace OpenPbd.Skinning
{
    /// <summary>
    /// A stick neighbour j of a skin handle i: its particle and its weighted rest offset w_j (X_j - X_i), with
    /// w_j = 1 / |X_j - X_i|^2 so that every neighbour direction counts alike, whatever its stick's length.
    /// </summary>
    public struct HandleNeighbour
    {
        public int Particle;
        public float3 WeightedRestOffset;
    }
}
