using System;
using System.Collections.Generic;
using System.Globalization;
using Newtonsoft.Json;
using Unity.Mathematics;

namespace OpenPbd.IO.Json
{
    /// <summary>
    /// One JSON object of known keys read from a <see cref="JsonCursor"/> into reused buffers (no token tree): its scalars,
    /// its arrays of numbers and of arrays of numbers, each with its line and column. Unknown properties are warned and
    /// skipped, a repeated property is an error (its second value is ignored), nested objects are skipped. The typed
    /// getters report a wrong or missing value with its JSON path and location, and return null. One buffer serves every
    /// element of an array in turn.
    /// </summary>
    sealed class JsonObjectBuffer
    {
        /// <summary>A value: a property's (located at the property, as a token tree's property is) or an array item's.</summary>
        public struct Value
        {
            public JsonToken Token;
            public double Number;
            public bool IsInteger;
            public bool IntegerOverflows;
            public long Integer;
            public string Text;
            public bool Bool;
            public int Line, Column;
            /// <summary>An array's items: [First, First + Count) of the items (a property's) or sub-items (an item's).</summary>
            public int First, Count;
            /// <summary>For an array: whether every item is a number, and an integer.</summary>
            public bool AllNumbers, AllIntegers;

            public bool IsNumber => Token == JsonToken.Integer || Token == JsonToken.Float;
        }

        readonly string[] m_Keys;
        readonly Value[] m_Values;
        Value[] m_Items = new Value[16], m_SubItems = new Value[16];
        int m_ItemCount, m_SubItemCount;
        readonly ConfigMessages m_Messages;
        JsonCursor m_Cursor;
        ulong m_Seen;
        List<string> m_UnknownNames;
        string m_BasePath, m_ArrayName;
        int m_Index;

        public JsonObjectBuffer(string[] keys, ConfigMessages messages)
        {
            if (keys.Length > 64) throw new ArgumentException("at most 64 keys", nameof(keys));
            m_Keys = keys;
            m_Values = new Value[keys.Length];
            m_Messages = messages;
        }

        public ConfigMessages Messages => m_Messages;

        /// <summary>The keys the object gave, bit i for key i (a null value included).</summary>
        public ulong Given => m_Seen;

        /// <summary>Line and column of the object (just after its "{").</summary>
        public int Line { get; private set; }
        public int Column { get; private set; }

        /// <summary>Starts reading the object at the cursor (on its StartObject), found at <paramref name="path"/>.</summary>
        public void Begin(JsonCursor cursor, string path) => Begin(cursor, path, null, 0);

        /// <summary>Starts reading the object at the cursor, item <paramref name="index"/> of the array <paramref name="arrayPath"/>.</summary>
        public void Begin(JsonCursor cursor, string arrayPath, int index) => Begin(cursor, null, arrayPath, index);

        void Begin(JsonCursor cursor, string path, string arrayPath, int index)
        {
            m_Cursor = cursor;
            m_BasePath = path;
            m_ArrayName = arrayPath;
            m_Index = index;
            Line = cursor.Line;
            Column = cursor.Column;
            m_Seen = 0;
            m_ItemCount = m_SubItemCount = 0;
            m_UnknownNames?.Clear();
        }

        /// <summary>The object's JSON path.</summary>
        public string Path => m_BasePath ?? m_ArrayName + "[" + m_Index.ToString(CultureInfo.InvariantCulture) + "]";

        public string PathOf(string key) => JsonCursor.Join(Path, key);

        /// <summary>
        /// Reads an array of objects (the cursor on its StartArray, left on its EndArray) into this buffer, one object at
        /// a time, calling <paramref name="read"/> with the buffer and the index of each; an item that is not an object is
        /// an error ("a <paramref name="element"/> must be an object"), skipped, and passed to <paramref name="notAnObject"/>.
        /// Returns the number of items.
        /// </summary>
        public int ReadEach(JsonCursor cursor, string arrayPath, string element, Action<JsonObjectBuffer, int> read, Action notAnObject = null)
        {
            int index = 0;
            while (cursor.Read() && cursor.Token != JsonToken.EndArray)
            {
                if (cursor.Token != JsonToken.StartObject)
                {
                    m_Messages.Error(cursor.Path, cursor.Line, cursor.Column, $"a {element} must be an object");
                    cursor.Skip(m_Messages);
                    notAnObject?.Invoke();
                }
                else
                {
                    Begin(cursor, arrayPath, index);
                    ReadAll();
                    read(this, index);
                }
                index++;
            }
            return index;
        }

        /// <summary>Reads the whole object (the cursor ends on its EndObject).</summary>
        public void ReadAll()
        {
            while (NextProperty(out int key)) Buffer(key);
        }

        /// <summary>
        /// Moves to the next known property and onto its value token, or returns false at the object's end. Unknown and
        /// repeated properties are reported and skipped here. The caller then <see cref="Buffer"/>s the value or reads it
        /// itself (leaving the cursor on the value's last token).
        /// </summary>
        public bool NextProperty(out int key)
        {
            while (true)
            {
                m_Cursor.Read();
                key = -1;
                if (m_Cursor.Token != JsonToken.PropertyName) return false;
                string name = (string)m_Cursor.Value;
                int line = m_Cursor.Line, column = m_Cursor.Column;
                key = KeyIndex(name);
                if (key < 0)
                {
                    string path = m_Cursor.Path;
                    if ((m_UnknownNames ??= new List<string>()).Contains(name)) m_Messages.Error(path, line, column, $"duplicate property \"{JsonCursor.Cut(name)}\"");
                    else
                    {
                        m_UnknownNames.Add(name);
                        m_Messages.Warning(path, line, column, $"unknown property \"{JsonCursor.Cut(name)}\" is ignored");
                    }
                    m_Cursor.Read();
                    m_Cursor.Skip(m_Messages);
                    continue;
                }
                if ((m_Seen & (1UL << key)) != 0)
                {
                    var first = m_Values[key];
                    m_Messages.Error(m_Cursor.Path, line, column, $"duplicate property \"{JsonCursor.Cut(name)}\" (first at line {first.Line}, column {first.Column}); the second is ignored");
                    m_Cursor.Read();
                    m_Cursor.Skip(m_Messages);
                    continue;
                }
                m_Seen |= 1UL << key;
                m_Cursor.Read();
                Scalar(ref m_Values[key], m_Cursor, line, column);
                return true;
            }
        }

        /// <summary>The index of a key: names read through the reader's name table, and the getters' literals, are the keys' own instances.</summary>
        int KeyIndex(string name)
        {
            for (int i = 0; i < m_Keys.Length; i++)
                if ((object)m_Keys[i] == name) return i;
            for (int i = 0; i < m_Keys.Length; i++)
                if (m_Keys[i] == name) return i;
            return -1;
        }

        /// <summary>Keeps the current property's value: a scalar, an array of scalars or of arrays of scalars; an object is skipped.</summary>
        public void Buffer(int key)
        {
            switch (m_Cursor.Token)
            {
                case JsonToken.StartArray:
                {
                    ref var v = ref m_Values[key];
                    v.First = m_ItemCount;
                    v.AllNumbers = v.AllIntegers = true;
                    while (m_Cursor.Read() && m_Cursor.Token != JsonToken.EndArray)
                    {
                        ref var item = ref Add(ref m_Items, ref m_ItemCount);
                        Scalar(ref item, m_Cursor, m_Cursor.Line, m_Cursor.Column);
                        if (m_Cursor.Token == JsonToken.StartArray) ReadSubArray(ref item);
                        else if (m_Cursor.Token == JsonToken.StartObject) m_Cursor.Skip(m_Messages);
                        v.AllNumbers &= item.IsNumber;
                        v.AllIntegers &= item.IsInteger;
                    }
                    v.Count = m_ItemCount - v.First;
                    break;
                }
                case JsonToken.StartObject:
                    m_Cursor.Skip(m_Messages);
                    break;
            }
        }

        void ReadSubArray(ref Value item)
        {
            item.First = m_SubItemCount;
            item.AllNumbers = item.AllIntegers = true;
            while (m_Cursor.Read() && m_Cursor.Token != JsonToken.EndArray)
            {
                ref var sub = ref Add(ref m_SubItems, ref m_SubItemCount);
                Scalar(ref sub, m_Cursor, m_Cursor.Line, m_Cursor.Column);
                item.AllNumbers &= sub.IsNumber;
                item.AllIntegers &= sub.IsInteger;
                if (m_Cursor.Token == JsonToken.StartArray || m_Cursor.Token == JsonToken.StartObject) m_Cursor.Skip(m_Messages);
            }
            item.Count = m_SubItemCount - item.First;
        }

        /// <summary>A new last value of <paramref name="values"/> (grown when full), written in place.</summary>
        static ref Value Add(ref Value[] values, ref int count)
        {
            if (count == values.Length) System.Array.Resize(ref values, 2 * count);
            return ref values[count++];
        }

        /// <summary>Writes the scalar at the cursor into <paramref name="v"/> (a container: its token only).</summary>
        static void Scalar(ref Value v, JsonCursor cursor, int line, int column)
        {
            v = default;
            v.Token = cursor.Token;
            v.Line = line;
            v.Column = column;
            switch (cursor.Token)
            {
                case JsonToken.Integer:
                    v.IsInteger = true;
                    if (cursor.Value is long integer)
                    {
                        v.Integer = integer;
                        v.Number = integer;
                    }
                    else
                    {
                        // Beyond long: Newtonsoft gives a System.Numerics.BigInteger, read through its text (the type is not
                        // referenced, as not every Unity profile references System.Numerics).
                        v.IntegerOverflows = true;
                        v.Text = Convert.ToString(cursor.Value, CultureInfo.InvariantCulture);
                        if (!double.TryParse(v.Text, NumberStyles.Float, CultureInfo.InvariantCulture, out v.Number))
                            v.Number = v.Text.StartsWith("-", StringComparison.Ordinal) ? double.NegativeInfinity : double.PositiveInfinity;
                    }
                    break;
                case JsonToken.Float:
                    v.Number = cursor.Value is double d ? d : Convert.ToDouble(cursor.Value, CultureInfo.InvariantCulture);
                    break;
                case JsonToken.String:
                    v.Text = (string)cursor.Value;
                    break;
                case JsonToken.Boolean:
                    v.Bool = (bool)cursor.Value;
                    break;
            }
        }

        // ---- reading the buffered values, reporting each wrong or missing one where it is ----

        int IndexOf(string key)
        {
            int i = KeyIndex(key);
            if (i < 0) throw new ArgumentException($"\"{key}\" is not a key of this object", nameof(key));
            return i;
        }

        /// <summary>Whether the object gave <paramref name="key"/> (a null value counts as not given; false for a key it does not know).</summary>
        public bool Has(string key)
        {
            int i = KeyIndex(key);
            return i >= 0 && (m_Seen & (1UL << i)) != 0 && m_Values[i].Token != JsonToken.Null;
        }

        /// <summary>The value of <paramref name="key"/> (valid when <see cref="Has"/>).</summary>
        public ref readonly Value this[string key] => ref m_Values[IndexOf(key)];

        /// <summary>The value of key number <paramref name="key"/> (valid when <see cref="Given"/> has its bit).</summary>
        public ref readonly Value ValueAt(int key) => ref m_Values[key];

        public ref readonly Value ArrayItem(in Value array, int i) => ref m_Items[array.First + i];
        public ref readonly Value SubItem(in Value item, int i) => ref m_SubItems[item.First + i];

        /// <summary>An error at the property <paramref name="key"/> when given, otherwise at the object.</summary>
        public void Error(string key, string message)
        {
            if (key != null && Has(key)) { ref readonly var v = ref this[key]; m_Messages.Error(PathOf(key), v.Line, v.Column, message); }
            else m_Messages.Error(Path, Line, Column, message);
        }

        public void Warning(string key, string message)
        {
            if (key != null && Has(key)) { ref readonly var v = ref this[key]; m_Messages.Warning(PathOf(key), v.Line, v.Column, message); }
            else m_Messages.Warning(Path, Line, Column, message);
        }

        /// <summary>An error at item <paramref name="i"/> of the array <paramref name="key"/>.</summary>
        public void ItemError(string key, int i, string message)
        {
            ref readonly var item = ref ArrayItem(this[key], i);
            m_Messages.Error(PathOf(key) + "[" + i.ToString(CultureInfo.InvariantCulture) + "]", item.Line, item.Column, message);
        }

        /// <summary>The given value of <paramref name="key"/>, or (reporting it when required) a null value when not given.</summary>
        ref readonly Value Get(string key, bool required)
        {
            int i = IndexOf(key);
            if ((m_Seen & (1UL << i)) != 0 && m_Values[i].Token != JsonToken.Null) return ref m_Values[i];
            if (required) Error(null, $"missing required \"{key}\"");
            return ref s_Missing;
        }

        /// <summary>What <see cref="Get"/> gives for a key not given (token None).</summary>
        static readonly Value s_Missing = default;

        public static string Describe(in Value v) => JsonCursor.Describe(v.Token, v.Text);

        /// <summary>The text of a number as the file gives it.</summary>
        public static string NumberText(in Value v) =>
            v.IntegerOverflows ? v.Text : v.IsInteger ? v.Integer.ToString(CultureInfo.InvariantCulture) : v.Number.ToString(CultureInfo.InvariantCulture);

        /// <summary>Why a number float32 cannot hold is refused: not finite in the file, or finite but beyond float32's range.</summary>
        static string NotFinite(string what, in Value v) => double.IsNaN(v.Number) || double.IsInfinity(v.Number)
            ? $"{what} must be finite, got {NumberText(v)}"
            : $"{what} is too large for float32 (beyond +-3.4e38), got {NumberText(v)}";

        public float? Float(string key)
        {
            ref readonly var v = ref Get(key, false);
            if (v.Token == JsonToken.None) return null;
            if (!v.IsNumber) { Error(key, $"{key} must be a number, got {Describe(v)}"); return null; }
            float f = (float)v.Number;
            if (!math.isfinite(f)) { Error(key, NotFinite(key, v)); return null; }
            return f;
        }

        public int? Int(string key, bool required = false)
        {
            ref readonly var v = ref Get(key, required);
            if (v.Token == JsonToken.None) return null;
            if (v.Token != JsonToken.Integer) { Error(key, $"{key} must be an integer, got {Describe(v)}"); return null; }
            if (v.IntegerOverflows || v.Integer < int.MinValue || v.Integer > int.MaxValue) { Error(key, $"{key} is out of range: {NumberText(v)}"); return null; }
            return (int)v.Integer;
        }

        public bool? Bool(string key)
        {
            ref readonly var v = ref Get(key, false);
            if (v.Token == JsonToken.None) return null;
            if (v.Token != JsonToken.Boolean) { Error(key, $"{key} must be true or false, got {Describe(v)}"); return null; }
            return v.Bool;
        }

        public string String(string key, bool required)
        {
            ref readonly var v = ref Get(key, required);
            if (v.Token == JsonToken.None) return null;
            if (v.Token != JsonToken.String) { Error(key, $"{key} must be a string, got {Describe(v)}"); return null; }
            return v.Text;
        }

        /// <summary>Whether <paramref name="key"/> is an array (reporting it when given and not one).</summary>
        public bool Array(string key, bool required, out Value array)
        {
            array = Get(key, required);
            if (array.Token == JsonToken.None) return false;
            if (array.Token != JsonToken.StartArray) { Error(key, $"{key} must be an array, got {Describe(array)}"); return false; }
            return true;
        }

        public float3? Vector(string key, bool required = false, float limit = float.MaxValue)
        {
            ref readonly var a = ref Get(key, required);
            if (a.Token == JsonToken.None) return null;
            if (a.Token != JsonToken.StartArray || a.Count != 3) { Error(key, $"{key} must be an array of 3 numbers, got {Describe(a)}"); return null; }
            var r = new float3();
            for (int i = 0; i < 3; i++)
            {
                ref readonly var x = ref ArrayItem(a, i);
                if (!x.IsNumber) { ItemError(key, i, $"{key}[{i}] must be a number, got {Describe(x)}"); return null; }
                float f = (float)x.Number;
                if (!math.isfinite(f)) { ItemError(key, i, NotFinite($"{key}[{i}]", x)); return null; }
                if (math.abs(f) > limit)
                {
                    ItemError(key, i, $"{key}[{i}] must be within +-{limit.ToString("G3", CultureInfo.InvariantCulture)}, got {NumberText(x)} (SimulationLimits)");
                    return null;
                }
                r[i] = f;
            }
            return r;
        }

        /// <summary>A particle id: a string, or an integer written as its decimal text.</summary>
        public string Id(string key)
        {
            ref readonly var v = ref Get(key, true);
            if (v.Token == JsonToken.None) return null;
            if (v.Token == JsonToken.String) return v.Text;
            if (v.Token == JsonToken.Integer) return NumberText(v);
            Error(key, $"{key} must be a string, got {Describe(v)}");
            return null;
        }
    }
}
