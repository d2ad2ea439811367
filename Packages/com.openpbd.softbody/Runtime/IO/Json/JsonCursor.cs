using System;
using System.Collections.Generic;
using System.IO;
using System.Text;
using Newtonsoft.Json;

namespace OpenPbd.IO.Json
{
    /// <summary>The errors and warnings of one read, each with its source, JSON path, line and column.</summary>
    sealed class ConfigMessages
    {
        readonly string m_Source;
        readonly List<ConfigMessage> m_Errors = new List<ConfigMessage>();
        readonly List<ConfigMessage> m_Warnings = new List<ConfigMessage>();

        public ConfigMessages(string source) { m_Source = source; }

        public int ErrorCount => m_Errors.Count;

        public void Error(string path, int line, int column, string message) => m_Errors.Add(new ConfigMessage(m_Source, path, line, column, message));
        public void Warning(string path, int line, int column, string message) => m_Warnings.Add(new ConfigMessage(m_Source, path, line, column, message));

        /// <summary>The result, messages in document order (by line and column, stable).</summary>
        public ConfigReadResult Result(ParticleConfig config) => new ConfigReadResult(config, Sorted(m_Errors), Sorted(m_Warnings));

        static List<ConfigMessage> Sorted(List<ConfigMessage> messages)
        {
            var keys = new long[messages.Count];
            var order = new int[messages.Count];
            for (int i = 0; i < keys.Length; i++)
            {
                keys[i] = ((long)messages[i].Line << 32) | (uint)messages[i].Column;
                order[i] = i;
            }
            Array.Sort(order, (x, y) => keys[x] != keys[y] ? keys[x].CompareTo(keys[y]) : x.CompareTo(y));
            var sorted = new List<ConfigMessage>(order.Length);
            foreach (int i in order) sorted.Add(messages[i]);
            return sorted;
        }
    }

    /// <summary>A problem that stops the read: malformed or truncated JSON, with where it is.</summary>
    sealed class JsonSyntaxException : Exception
    {
        public JsonSyntaxException(string path, int line, int column, string message) : base(message)
        {
            Path = path;
            Line = line;
            Column = column;
        }

        public string Path { get; }
        public int Line { get; }
        public int Column { get; }
    }

    /// <summary>
    /// A forward-only cursor over a <see cref="JsonTextReader"/>: skips comments, keeps the path of the open containers
    /// (built into a string only when a message needs it), and turns malformed or truncated text into a
    /// <see cref="JsonSyntaxException"/> that says where the text ends inside what. Depth is limited to 64.
    /// </summary>
    sealed class JsonCursor : IDisposable
    {
        public const int MaxDepth = 64;

        struct Level
        {
            public bool IsArray;
            public string Name;  // the current property of an object
            public int Index;    // the current item of an array, -1 before the first
        }

        readonly CountingReader m_Text;
        readonly Tokenizer m_Reader;
        readonly Level[] m_Levels = new Level[MaxDepth + 2];
        int m_Depth;
        bool m_SawComment;

        public JsonCursor(TextReader text, long totalBytes, Func<long> bytesRead, Action<long, long> progress, JsonNameTable names)
        {
            m_Text = new CountingReader(text, totalBytes, bytesRead, progress);
            m_Reader = new Tokenizer(m_Text)
            {
                MaxDepth = MaxDepth,
                DateParseHandling = DateParseHandling.None,
                FloatParseHandling = FloatParseHandling.Double,
                PropertyNameTable = names,
            };
        }

        JsonToken m_Token;

        /// <summary>The current token (kept here: at the end of the text it is None) and its value (the tokenizer's, a field read: <see cref="Tokenizer"/> is sealed).</summary>
        public JsonToken Token => m_Token;
        public object Value => m_Reader.Value;
        public int Line => m_Reader.LineNumber;
        public int Column => m_Reader.LinePosition;

        /// <summary>Whether the text held no characters at all, and whether it held comments.</summary>
        public bool TextWasEmpty => m_Text.CharsRead == 0;
        public bool SawComment => m_SawComment;

        /// <summary>
        /// Moves to the next token that is not a comment; false at the end of the text after the root value. Malformed
        /// text throws Newtonsoft's <see cref="JsonReaderException"/>: the caller turns it into a located message with
        /// <see cref="Located"/> (no try region here, which would keep this hot loop's locals in memory).
        /// </summary>
        public bool Read()
        {
            if (!m_Reader.Read()) return End();
            var token = m_Reader.TokenType;
            if (token == JsonToken.Comment && (token = SkipComments()) == JsonToken.None) return End();
            m_Token = token;
            // Newtonsoft also reads JavaScript that is not JSON: a constructor "new Date(1)", "undefined".
            if (token == JsonToken.StartConstructor || token == JsonToken.EndConstructor || token == JsonToken.Undefined) throw NotJson(token);
            Track();
            return true;
        }

        JsonToken SkipComments()
        {
            m_SawComment = true;
            while (m_Reader.Read())
                if (m_Reader.TokenType != JsonToken.Comment) return m_Reader.TokenType;
            return JsonToken.None;
        }

        bool End()
        {
            m_Token = JsonToken.None;
            if (m_Depth > 0) throw Truncated(null);
            m_Text.Finish();
            return false;
        }

        JsonSyntaxException NotJson(JsonToken token) => new JsonSyntaxException(Path, m_Reader.LineNumber, m_Reader.LinePosition, token == JsonToken.Undefined
            ? "invalid JSON: undefined is JavaScript, not JSON (use null or leave the property out)"
            : "invalid JSON: a constructor (new Name(...)) is JavaScript, not JSON");

        /// <summary>Whether <paramref name="e"/> is what <see cref="Read"/> throws for malformed text: its own located error, or Newtonsoft's.</summary>
        public static bool IsSyntaxError(Exception e) => e is JsonSyntaxException || e is JsonReaderException;

        /// <summary>
        /// The located error for an exception <see cref="IsSyntaxError"/> accepts: the cursor's own as it is, Newtonsoft's
        /// located here (where the text ends inside what, when it was cut short).
        /// </summary>
        public JsonSyntaxException Located(Exception e) => e as JsonSyntaxException ?? Syntax((JsonReaderException)e);

        JsonSyntaxException Syntax(JsonReaderException e)
        {
            if (m_Text.SawEnd) return Truncated(e.Message.StartsWith("Unterminated string", StringComparison.Ordinal) ? "string" : null);
            string what = e.Message.Contains("MaxDepth") ? $"nested deeper than {MaxDepth} levels" : FirstSentence(e.Message);
            return new JsonSyntaxException(e.Path ?? "", e.LineNumber, e.LinePosition, "invalid JSON: " + what);
        }

        void Track()
        {
            switch (m_Token)
            {
                case JsonToken.PropertyName:
                    m_Levels[m_Depth - 1].Name = (string)m_Reader.Value;
                    return;
                case JsonToken.EndObject:
                case JsonToken.EndArray:
                    m_Depth--;
                    return;
            }
            if (m_Depth > 0 && m_Levels[m_Depth - 1].IsArray) m_Levels[m_Depth - 1].Index++;
            if (m_Token == JsonToken.StartObject || m_Token == JsonToken.StartArray)
                m_Levels[m_Depth++] = new Level { IsArray = m_Token == JsonToken.StartArray, Index = -1 };
        }

        JsonSyntaxException Truncated(string what)
        {
            string kind = what ?? (m_Depth > 0 && m_Levels[m_Depth - 1].IsArray ? "array" : "object");
            string inside = what == "string" ? Path : ContainerPath();
            return new JsonSyntaxException(inside, m_Reader.LineNumber, m_Reader.LinePosition,
                $"the file ends inside {(inside.Length == 0 ? "the root object" : inside)} (unterminated {kind})");
        }

        /// <summary>The path of the innermost open container (empty for the root).</summary>
        string ContainerPath()
        {
            var sb = new StringBuilder();
            for (int i = 0; i < m_Depth - 1; i++) Append(sb, m_Levels[i]);
            return sb.ToString();
        }

        /// <summary>The JSON path of the current token, as Newtonsoft writes it (<c>sticks[3].b</c>, <c>['odd key']</c>).</summary>
        public string Path
        {
            get
            {
                var sb = new StringBuilder();
                int depth = m_Token == JsonToken.StartObject || m_Token == JsonToken.StartArray ? m_Depth - 1 : m_Depth;
                for (int i = 0; i < depth; i++) Append(sb, m_Levels[i]);
                return sb.ToString();
            }
        }

        static void Append(StringBuilder sb, Level level)
        {
            if (level.IsArray) { if (level.Index >= 0) sb.Append('[').Append(level.Index).Append(']'); }
            else if (level.Name != null) AppendName(sb, level.Name);
        }

        static readonly char[] SpecialCharacters = { '.', ' ', '\'', '/', '"', '[', ']', '(', ')', '\t', '\n', '\r', '\f', '\b', '\\', '\u0085', '\u2028', '\u2029' };

        /// <summary>Appends ".name" (or "name" at the start), or "['name']" when the name has characters a path cannot hold.</summary>
        public static void AppendName(StringBuilder sb, string name)
        {
            if (name.IndexOfAny(SpecialCharacters) >= 0) sb.Append("['").Append(name.Replace("'", "\\'")).Append("']");
            else { if (sb.Length > 0) sb.Append('.'); sb.Append(name); }
        }

        public static string Join(string path, string name)
        {
            var sb = new StringBuilder(path);
            AppendName(sb, name);
            return sb.ToString();
        }

        /// <summary>
        /// Skips the value at the cursor (a scalar, or a container with everything in it), reporting duplicate property
        /// names inside it as the rest of the document does.
        /// </summary>
        public void Skip(ConfigMessages messages)
        {
            if (Token == JsonToken.StartArray)
            {
                while (Read() && Token != JsonToken.EndArray) Skip(messages);
            }
            else if (Token == JsonToken.StartObject)
            {
                HashSet<string> names = null;
                while (Read() && Token == JsonToken.PropertyName)
                {
                    string name = (string)Value;
                    if (!(names ??= new HashSet<string>()).Add(name)) messages.Error(Path, Line, Column, $"duplicate property \"{Cut(name)}\"");
                    Read();
                    Skip(messages);
                }
            }
        }

        /// <summary>The longest piece of the file a message quotes; a longer one is cut with "...".</summary>
        public const int MaxQuoted = 80;

        /// <summary>How a value's token is named in messages: a string quoted (cut to <see cref="MaxQuoted"/> characters), otherwise its type.</summary>
        public static string Describe(JsonToken token, object value)
        {
            switch (token)
            {
                case JsonToken.String: return "\"" + Cut(value as string ?? "") + "\"";
                case JsonToken.StartObject: return "an object";
                case JsonToken.StartArray: return "an array";
                case JsonToken.Boolean: return "a boolean";
                case JsonToken.Integer: return "an integer";
                case JsonToken.Float: return "a number with a fraction or exponent";
                case JsonToken.Null: return "null";
                default: return token.ToString().ToLowerInvariant();
            }
        }

        /// <summary><paramref name="text"/>, cut to <see cref="MaxQuoted"/> characters with "..." when longer.</summary>
        public static string Cut(string text) => text.Length <= MaxQuoted ? text : text.Substring(0, MaxQuoted) + "...";

        static string FirstSentence(string message)
        {
            int cut = message.IndexOf(" Path '", StringComparison.Ordinal);
            if (cut < 0) cut = message.IndexOf(", line ", StringComparison.Ordinal);
            return cut > 0 ? message.Substring(0, cut) : message;
        }

        public void Dispose() => ((IDisposable)m_Reader).Dispose();

        /// <summary>
        /// Newtonsoft's tokenizer as a sealed type, so that the cursor's calls (three per token: Read, TokenType, Value)
        /// are direct and its small getters inline, where calls through <see cref="JsonTextReader"/> stay virtual
        /// without a profile-guided JIT (Unity's Mono and IL2CPP, the harness's benchmarks).
        /// </summary>
        sealed class Tokenizer : JsonTextReader
        {
            public Tokenizer(TextReader text) : base(text) { }
        }

        /// <summary>
        /// Passes the text through, noting whether its end was reached and how many characters were read, and reports
        /// progress (bytes read of the total) at most once per megabyte, from the buffer refills, never per token.
        /// </summary>
        sealed class CountingReader : TextReader
        {
            const long ProgressStep = 1 << 20;
            readonly TextReader m_Inner;
            readonly long m_Total;
            readonly Func<long> m_BytesRead;
            readonly Action<long, long> m_Progress;
            long m_NextReport = ProgressStep;

            public CountingReader(TextReader inner, long total, Func<long> bytesRead, Action<long, long> progress)
            {
                m_Inner = inner;
                m_Total = total;
                m_BytesRead = bytesRead;
                m_Progress = progress;
            }

            public long CharsRead { get; private set; }
            public bool SawEnd { get; private set; }

            public override int Peek() => m_Inner.Peek();

            public override int Read()
            {
                int c = m_Inner.Read();
                Count(c < 0 ? 0 : 1);
                return c;
            }

            public override int Read(char[] buffer, int index, int count)
            {
                int n = m_Inner.Read(buffer, index, count);
                Count(n);
                return n;
            }

            void Count(int n)
            {
                if (n == 0) { SawEnd = true; return; }
                CharsRead += n;
                if (m_Progress == null) return;
                long bytes = m_BytesRead();
                if (bytes >= m_NextReport)
                {
                    m_Progress(bytes, m_Total);
                    m_NextReport = bytes + ProgressStep;
                }
            }

            /// <summary>The last report: everything was read.</summary>
            public void Finish()
            {
                if (m_Progress != null && m_NextReport != long.MaxValue) m_Progress(m_Total, m_Total);
                m_NextReport = long.MaxValue;
            }

            protected override void Dispose(bool disposing)
            {
                if (disposing) m_Inner.Dispose();
                base.Dispose(disposing);
            }
        }
    }
}
