using System.Collections.Generic;
using Unity.Mathematics;

namespace OpenPbd.Skinning
{
    /// <summary>A uniform grid over points for k-nearest queries (rings of cells searched outward until no closer point can exist).</summary>
    sealed class PointGrid
    {
        readonly IReadOnlyList<float3> m_Points;
        readonly float3 m_Min;
        readonly float m_Cell;
        readonly int3 m_Size;
        readonly int[] m_Start, m_Entries;

        public PointGrid(IReadOnlyList<float3> points)
        {
            m_Points = points;
            float3 min = float.PositiveInfinity, max = float.NegativeInfinity;
            for (int i = 0; i < points.Count; i++)
            {
                OpenPbd.Check.Finite(points[i], $"particles[{i}]");
                min = math.min(min, points[i]);
                max = math.max(max, points[i]);
            }
            float3 extent = math.max(max - min, 1e-6f);
            // About two points per cell.
            m_Cell = math.max(1e-6f, math.pow(extent.x * extent.y * extent.z * 2f / points.Count, 1f / 3f));
            m_Cell = math.max(m_Cell, math.cmax(extent) / 256f);
            m_Min = min;
            m_Size = (int3)math.floor(extent / m_Cell) + 1;
            int cells = m_Size.x * m_Size.y * m_Size.z;
            m_Start = new int[cells + 1];
            m_Entries = new int[points.Count];
            for (int i = 0; i < points.Count; i++) m_Start[CellIndex(CellOf(points[i])) + 1]++;
            for (int c = 0; c < cells; c++) m_Start[c + 1] += m_Start[c];
            var fill = (int[])m_Start.Clone();
            for (int i = 0; i < points.Count; i++) m_Entries[fill[CellIndex(CellOf(points[i]))]++] = i;
        }

        int3 CellOf(float3 p) => math.clamp((int3)math.floor((p - m_Min) / m_Cell), int3.zero, m_Size - 1);
        int CellIndex(int3 c) => (c.x * m_Size.y + c.y) * m_Size.z + c.z;

        /// <summary>Fills the <paramref name="want"/> nearest points (sorted by distance); returns how many were found.</summary>
        public int Nearest(float3 p, int want, int[] nearest, float[] distances)
        {
            int count = 0;
            int3 home = CellOf(p);
            int maxRing = math.cmax(m_Size);
            for (int ring = 0; ring <= maxRing; ring++)
            {
                int3 lo = math.max(home - ring, int3.zero), hi = math.min(home + ring, m_Size - 1);
                for (int x = lo.x; x <= hi.x; x++)
                    for (int y = lo.y; y <= hi.y; y++)
                    {
                        // Inside the ring's cube only its two z faces are new; on its x or y faces every z is.
                        bool side = math.abs(x - home.x) == ring || math.abs(y - home.y) == ring;
                        if (side)
                            for (int z = lo.z; z <= hi.z; z++) Visit(new int3(x, y, z), p, want, ref count, nearest, distances);
                        else
                        {
                            if (home.z - ring >= 0) Visit(new int3(x, y, home.z - ring), p, want, ref count, nearest, distances);
                            if (ring > 0 && home.z + ring < m_Size.z) Visit(new int3(x, y, home.z + ring), p, want, ref count, nearest, distances);
                        }
                    }
                // Points beyond this ring are at least ring * cell away (minus the query's offset inside its cell).
                if (count == want && distances[count - 1] <= ring * m_Cell) break;
            }
            return count;
        }

        /// <summary>Inserts the points of one cell into the sorted nearest list.</summary>
        void Visit(int3 cell, float3 p, int want, ref int count, int[] nearest, float[] distances)
        {
            int c = CellIndex(cell);
            for (int e = m_Start[c]; e < m_Start[c + 1]; e++)
            {
                int i = m_Entries[e];
                float d = math.distance(p, m_Points[i]);
                if (count < want) count++;
                else if (d >= distances[count - 1]) continue;
                int slot = count - 1;
                while (slot > 0 && distances[slot - 1] > d) { distances[slot] = distances[slot - 1]; nearest[slot] = nearest[slot - 1]; slot--; }
                distances[slot] = d;
                nearest[slot] = i;
            }
        }
    }
}
