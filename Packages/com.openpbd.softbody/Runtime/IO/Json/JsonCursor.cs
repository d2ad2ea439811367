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

        readonly JsonTokenSource m_Source;
        readonly long m_TotalBytes;
        readonly Action<long, long> m_Progress;
        long m_NextReport = ProgressStep;
        readonly Level[] m_Levels = new Level[MaxDepth + 2];
        int m_Depth;
        bool m_SawComment;
        JsonTokenChunk m_Chunk;
        int m_Next;

        /// <summary>Progress is reported at most once per this many bytes, and once at the end.</summary>
        const long ProgressStep = 1 << 20;

        /// <param name="text">The text, read (and closed on <see cref="Dispose"/>) by the token source.</param>
        /// <param name="totalBytes">The text's size, for progress.</param>
        /// <param name="bytesRead">Bytes of the source consumed so far (called on the tokenizing thread), or null.</param>
        /// <param name="progress">Called on this thread with bytes read and the total (see <see cref="ProgressStep"/>), or null.</param>
        /// <param name="names">The property names to read without allocating.</param>
        /// <param name="background">Whether a second thread tokenizes ahead (<see cref="JsonTokenSource"/>).</param>
        public JsonCursor(TextReader text, long totalBytes, Func<long> bytesRead, Action<long, long> progress, JsonNameTable names, bool background)
        {
            m_TotalBytes = totalBytes;
            m_Progress = progress;
            m_Source = new JsonTokenSource(text, progress == null ? null : bytesRead, names, background);
        }

        JsonToken m_Token;
        object m_Value;
        int m_Line, m_Column;

        /// <summary>The current token (at the end of the text it is None), its value, and the line and column after it (at the end: where the text ended).</summary>
        public JsonToken Token => m_Token;
        public object Value => m_Value;
        public int Line => m_Line;
        public int Column => m_Column;

        /// <summary>Whether the text held no characters at all, and whether it held comments.</summary>
        public bool TextWasEmpty => m_Chunk != null && m_Chunk.IsLast && m_Chunk.CharsRead == 0;
        public bool SawComment => m_SawComment;

        /// <summary>
        /// Moves to the next token that is not a comment; false at the end of the text after the root value. Malformed
        /// text throws Newtonsoft's <see cref="JsonReaderException"/>: the caller turns it into a located message with
        /// <see cref="Located"/> (no try region here, which would keep this hot loop's locals in memory).
        /// </summary>
        public bool Read()
        {
            if (!NextToken()) return End();
            var token = m_Token;
            if (token == JsonToken.Comment && (token = SkipComments()) == JsonToken.None) return End();
            // Newtonsoft also reads JavaScript that is not JSON: a constructor "new Date(1)", "undefined".
            if (token == JsonToken.StartConstructor || token == JsonToken.EndConstructor || token == JsonToken.Undefined) throw NotJson(token);
            Track();
            return true;
        }

        JsonToken SkipComments()
        {
            m_SawComment = true;
            while (NextToken())
                if (m_Token != JsonToken.Comment) return m_Token;
            return JsonToken.None;
        }

        /// <summary>
        /// Moves to the source's next token; false at the end of the text (the line and column then say where it ended);
        /// rethrows, on this thread, what the tokenizer threw there. Reports progress as each chunk comes.
        /// </summary>
        bool NextToken()
        {
            if (m_Chunk == null || m_Next == m_Chunk.Count)
            {
                if (m_Chunk != null && m_Chunk.IsLast)
                {
                    m_Line = m_Chunk.EndLine;
                    m_Column = m_Chunk.EndColumn;
                    m_Chunk.Error?.Throw();
                    return false;
                }
                m_Chunk = m_Source.Next(m_Chunk);
                m_Next = 0;
                Report(m_Chunk.Bytes);
                return NextToken();
            }
            ref readonly var t = ref m_Chunk.Tokens[m_Next++];
            m_Token = t.Token;
            m_Value = t.Value;
            m_Line = t.Line;
            m_Column = t.Column;
            return true;
        }

        void Report(long bytes)
        {
            if (m_Progress == null || bytes < m_NextReport || bytes >= m_TotalBytes) return; // the end is reported once, by End
            m_Progress(bytes, m_TotalBytes);
            m_NextReport = bytes + ProgressStep;
        }

        bool End()
        {
            m_Token = JsonToken.None;
            m_Value = null;
            if (m_Depth > 0) throw Truncated(null);
            if (m_Progress != null && m_NextReport != long.MaxValue) m_Progress(m_TotalBytes, m_TotalBytes); // the last report: everything was read
            m_NextReport = long.MaxValue;
            return false;
        }

        JsonSyntaxException NotJson(JsonToken token) => new JsonSyntaxException(Path, m_Line, m_Column, token == JsonToken.Undefined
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
            if (m_Chunk != null && m_Chunk.IsLast && m_Chunk.SawEnd) return Truncated(e.Message.StartsWith("Unterminated string", StringComparison.Ordinal) ? "string" : null);
            string what = e.Message.Contains("MaxDepth") ? $"nested deeper than {MaxDepth} levels" : FirstSentence(e.Message);
            return new JsonSyntaxException(e.Path ?? "", e.LineNumber, e.LinePosition, "invalid JSON: " + what);
        }

        void Track()
        {
            switch (m_Token)
            {
                case JsonToken.PropertyName:
                    m_Levels[m_Depth - 1].Name = (string)m_Value;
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
            return new JsonSyntaxException(inside, m_Line, m_Column,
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

        public void Dispose() => m_Source.Dispose();
    }
}
