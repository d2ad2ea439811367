using System.Collections.Generic;

namespace OpenPbd.JBeam
{
    /// <summary>The kinds of value in JBeam text.</summary>
    public enum JBeamValueKind : byte { Null, Bool, Number, String, Array, Object }

    /// <summary>
    /// A parsed JBeam value with the line and column where it starts. Objects keep their members in order; a key given
    /// twice keeps its last value (the parser warns).
    /// </summary>
    public sealed class JBeamValue
    {
        public JBeamValueKind Kind;
        public double Number;
        public string String;
        public bool Bool;
        public List<JBeamValue> Items;
        public List<KeyValuePair<string, JBeamValue>> Members;
        public int Line;
        public int Column;

        public bool IsNull => Kind == JBeamValueKind.Null;

        /// <summary>The member named <paramref name="key"/>, or null.</summary>
        public JBeamValue this[string key]
        {
            get
            {
                if (Members == null) return null;
                for (int i = 0; i < Members.Count; i++)
                    if (Members[i].Key == key) return Members[i].Value;
                return null;
            }
        }

        /// <summary>Sets a member, replacing an existing one of the same key in place; returns whether it replaced.</summary>
        public bool Set(string key, JBeamValue value)
        {
            for (int i = 0; i < Members.Count; i++)
                if (Members[i].Key == key)
                {
                    Members[i] = new KeyValuePair<string, JBeamValue>(key, value);
                    return true;
                }
            Members.Add(new KeyValuePair<string, JBeamValue>(key, value));
            return false;
        }

        public override string ToString() => Kind switch
        {
            JBeamValueKind.Null => "null",
            JBeamValueKind.Bool => Bool ? "true" : "false",
            JBeamValueKind.Number => Number.ToString(System.Globalization.CultureInfo.InvariantCulture),
            JBeamValueKind.String => "\"" + String + "\"",
            JBeamValueKind.Array => $"[{Items.Count} items]",
            _ => $"{{{Members.Count} members}}",
        };
    }
}
