using System;
using System.Collections;
using System.Collections.Generic;
using System.Globalization;

namespace OpenPbd.IO
{
    /// <summary>
    /// The particles' ids by particle index. While every id is one prefix and its particle's index in decimal ("p0",
    /// "p1", ... or "0", "1", ...: generated bodies and <see cref="ParticleConfigWriter"/> write them so), the list holds
    /// no string at all, only the prefix and the count, and builds an id when it is asked for one; the first id that
    /// breaks the pattern turns it into a plain list of strings. Either way it answers as a
    /// <see cref="List{T}"/> of the same ids would (an <see cref="IList{T}"/>; enumerating it while it changes throws, as
    /// a list's enumerator does), except that a numbered id read twice is two equal strings, not one instance.
    /// <para>
    /// Why: a body of a million particles would otherwise keep a million small strings alive, which every garbage
    /// collection of the load (and, in Unity, of the game after it) has to mark; the numbered form keeps none.
    /// </para>
    /// </summary>
    public sealed class ParticleIdList : IList<string>, IReadOnlyList<string>
    {
        List<string> m_Ids;   // null while the ids are numbered
        string m_Prefix;      // the numbered ids' prefix, set by the first id ("p0": "p")
        int m_Count;          // the numbered ids' count
        int m_Version;        // changes with every change, for the enumerator

        /// <summary>Whether every id so far is the prefix and its index (true for an empty list).</summary>
        public bool IsNumbered => m_Ids == null;

        public int Count => m_Ids?.Count ?? m_Count;

        public bool IsReadOnly => false;

        /// <summary>The id of particle <paramref name="index"/> (a numbered id is built anew on each call).</summary>
        public string this[int index]
        {
            get
            {
                if (m_Ids != null) return m_Ids[index];
                if ((uint)index >= (uint)m_Count) throw new ArgumentOutOfRangeException(nameof(index), index, $"the list holds {m_Count} ids");
                return m_Prefix + index.ToString(CultureInfo.InvariantCulture);
            }
            set
            {
                if (m_Ids == null)
                {
                    if ((uint)index >= (uint)m_Count) throw new ArgumentOutOfRangeException(nameof(index), index, $"the list holds {m_Count} ids");
                    m_Version++;
                    if (NumberedIndexOf(value) == index) return;
                    Unnumber();
                }
                m_Ids[index] = value;
                m_Version++;
            }
        }

        public void Add(string id)
        {
            m_Version++;
            if (m_Ids == null)
            {
                if (IsNext(id))
                {
                    if (m_Count == 0) m_Prefix = id.Substring(0, id.Length - 1);
                    m_Count++;
                    return;
                }
                Unnumber();
            }
            m_Ids.Add(id);
        }

        /// <summary>Inserts <paramref name="id"/> at <paramref name="index"/> (at the end: <see cref="Add"/>).</summary>
        public void Insert(int index, string id)
        {
            if ((uint)index > (uint)Count) throw new ArgumentOutOfRangeException(nameof(index), index, $"the list holds {Count} ids");
            if (index == Count) { Add(id); return; }
            Unnumber();
            m_Ids.Insert(index, id);
            m_Version++;
        }

        public void RemoveAt(int index)
        {
            if ((uint)index >= (uint)Count) throw new ArgumentOutOfRangeException(nameof(index), index, $"the list holds {Count} ids");
            m_Version++;
            if (m_Ids == null && index == m_Count - 1) { m_Count--; return; } // the last numbered id: still numbered
            Unnumber();
            m_Ids.RemoveAt(index);
        }

        /// <summary>Removes the first particle id equal to <paramref name="id"/>; false when there is none.</summary>
        public bool Remove(string id)
        {
            int index = IndexOf(id);
            if (index < 0) return false;
            RemoveAt(index);
            return true;
        }

        public void CopyTo(string[] array, int arrayIndex)
        {
            if (array == null) throw new ArgumentNullException(nameof(array));
            if (arrayIndex < 0 || array.Length - arrayIndex < Count) throw new ArgumentException($"the array holds fewer than {Count} ids from {arrayIndex}", nameof(arrayIndex));
            for (int i = 0; i < Count; i++) array[arrayIndex + i] = this[i];
        }

        /// <summary>Whether adding <paramref name="id"/> would keep the list numbered.</summary>
        internal bool IsNext(string id)
        {
            if (m_Ids != null || id == null) return false;
            if (m_Count == 0) return id.Length > 0 && id[id.Length - 1] == '0';
            return NumberOf(id) == m_Count;
        }

        /// <summary>The index of the first particle with id <paramref name="id"/>, or -1.</summary>
        public int IndexOf(string id) => m_Ids != null ? m_Ids.IndexOf(id) : NumberedIndexOf(id);

        public bool Contains(string id) => IndexOf(id) >= 0;

        public void Clear()
        {
            m_Version++;
            m_Ids = null;
            m_Prefix = null;
            m_Count = 0;
        }

        public IEnumerator<string> GetEnumerator()
        {
            int version = m_Version;
            for (int i = 0; ; i++)
            {
                if (version != m_Version) throw new InvalidOperationException("the particle ids were changed during the enumeration");
                if (i >= Count) yield break;
                yield return this[i];
            }
        }

        IEnumerator IEnumerable.GetEnumerator() => GetEnumerator();

        /// <summary>While numbered: the index that <paramref name="id"/> names, or -1 when it names none of the list.</summary>
        int NumberedIndexOf(string id)
        {
            if (id == null || m_Count == 0) return -1;
            int index = NumberOf(id);
            return index >= 0 && index < m_Count ? index : -1;
        }

        /// <summary>The number <paramref name="id"/> writes after the prefix (see <see cref="Number"/>), or -1 when it does not start with the prefix.</summary>
        int NumberOf(string id) => id.StartsWith(m_Prefix, StringComparison.Ordinal) ? Number(id, m_Prefix.Length) : -1;

        /// <summary>Turns the numbered ids into strings, for an id that breaks the pattern.</summary>
        void Unnumber()
        {
            if (m_Ids != null) return;
            m_Ids = new List<string>(m_Count + 1);
            for (int i = 0; i < m_Count; i++) m_Ids.Add(m_Prefix + i.ToString(CultureInfo.InvariantCulture));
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
                if (c < '0' || c > '9') return -1;
                n = n * 10 + (c - '0');
            }
            return n <= int.MaxValue ? (int)n : -1;
        }
    }
}
