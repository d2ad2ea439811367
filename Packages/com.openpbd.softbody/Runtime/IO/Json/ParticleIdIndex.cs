using System;
using System.Collections.Generic;

namespace OpenPbd.IO.Json
{
    /// <summary>
    /// The particles' ids and their indices. While every id so far is one prefix and its particle's index in decimal
    /// ("p0", "p1", ... or "0", "1", ...), as generated bodies write them, an id is resolved by reading its number and
    /// nothing is stored; the first id that breaks the pattern (or a particle without one) moves every id into a
    /// dictionary, which serves from then on. Either way the answers are those of the dictionary alone.
    /// </summary>
    sealed class ParticleIdIndex
    {
        readonly List<string> m_Ids;
        Dictionary<string, int> m_Map;
        string m_Prefix;
        int m_Count;

        /// <summary>An index over <paramref name="ids"/>, the ids by particle index ("" for a particle without one).</summary>
        public ParticleIdIndex(List<string> ids) { m_Ids = ids; }

        /// <summary>
        /// Gives the next particle (index <paramref name="index"/>, after every earlier one) the id <paramref name="id"/>
        /// (null: none). Returns the index of an earlier particle with the same id, which keeps it, or -1.
        /// </summary>
        public int Add(string id, int index)
        {
            if (m_Map == null)
            {
                if (id != null && IsPatternId(id, index))
                {
                    m_Count = index + 1;
                    return -1;
                }
                m_Map = new Dictionary<string, int>();
                for (int i = 0; i < m_Count; i++) m_Map.Add(m_Ids[i], i);
            }
            if (id == null) return -1;
            return m_Map.TryAdd(id, index) ? -1 : m_Map[id]; // one lookup for the usual, new id
        }

        /// <summary>The index of the particle with id <paramref name="id"/>.</summary>
        public bool TryGetIndex(string id, out int index)
        {
            if (m_Map != null) return m_Map.TryGetValue(id, out index);
            index = Number(id, m_Prefix == null ? 0 : m_Prefix.Length);
            return index >= 0 && index < m_Count && id.StartsWith(m_Prefix, StringComparison.Ordinal);
        }

        /// <summary>Whether <paramref name="id"/> is the prefix and <paramref name="index"/>; the first id (a prefix and "0") sets the prefix.</summary>
        bool IsPatternId(string id, int index)
        {
            if (index == 0 && id.Length > 0 && id[id.Length - 1] == '0') m_Prefix = id.Substring(0, id.Length - 1);
            return m_Prefix != null && Number(id, m_Prefix.Length) == index && id.StartsWith(m_Prefix, StringComparison.Ordinal);
        }

        /// <summary>The number that <paramref name="id"/> writes from <paramref name="start"/> to its end, in decimal without leading zeros; -1 when it is not one below 2^31.</summary>
        static int Number(string id, int start)
        {
            int length = id.Length - start;
            if (length <= 0 || length > 10 || (id[start] == '0' && length > 1)) return -1;
            long n = 0;
            for (int i = start; i < id.Length; i++)
            {
                char c = id[i];
                if (!IsDigit(c)) return -1;
                n = n * 10 + (c - '0');
            }
            return n <= int.MaxValue ? (int)n : -1;
        }

        static bool IsDigit(char c) => c >= '0' && c <= '9';
    }
}
