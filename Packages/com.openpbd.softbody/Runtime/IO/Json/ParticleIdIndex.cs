using System.Collections.Generic;

namespace OpenPbd.IO.Json
{
    /// <summary>
    /// The particles' ids and their indices, for a reader that adds each particle's id here and then to the
    /// <see cref="ParticleIdList"/> it was made over. While that list is numbered (every id a prefix and its index), an
    /// id is resolved by reading its number and nothing is stored; the first id that breaks the pattern (or a particle
    /// without one) moves every id into a dictionary, which serves from then on. Either way the answers are those of the
    /// dictionary alone.
    /// </summary>
    sealed class ParticleIdIndex
    {
        readonly ParticleIdList m_Ids;
        Dictionary<string, int> m_Map;

        /// <summary>An index over <paramref name="ids"/>, the ids by particle index ("" for a particle without one).</summary>
        public ParticleIdIndex(ParticleIdList ids) { m_Ids = ids; }

        /// <summary>
        /// Gives the next particle (index <paramref name="index"/>, after every earlier one; the caller adds its id to the
        /// list next) the id <paramref name="id"/> (null: none). Returns the index of an earlier particle with the same id,
        /// which keeps it, or -1.
        /// </summary>
        public int Add(string id, int index)
        {
            if (m_Map == null)
            {
                if (index == m_Ids.Count && m_Ids.IsNext(id)) return -1; // numbered ids are distinct
                m_Map = new Dictionary<string, int>();
                for (int i = 0; i < m_Ids.Count; i++)
                    if (m_Ids[i] != null) m_Map.TryAdd(m_Ids[i], i); // the first particle of an id keeps it
            }
            if (id == null) return -1;
            return m_Map.TryAdd(id, index) ? -1 : m_Map[id]; // one lookup for the usual, new id
        }

        /// <summary>The index of the particle with id <paramref name="id"/>.</summary>
        public bool TryGetIndex(string id, out int index)
        {
            if (m_Map != null) return m_Map.TryGetValue(id, out index);
            index = m_Ids.IndexOf(id);
            return index >= 0;
        }
    }
}
