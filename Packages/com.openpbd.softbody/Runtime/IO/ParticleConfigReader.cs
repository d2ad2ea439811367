using System;
using System.IO;
using System.Text;
using Newtonsoft.Json;
using OpenPbd.IO.Json;

namespace OpenPbd.IO
{
    /// <summary>
    /// Reads the thesis' particle configuration (format "openpbd-softbody", version 1; schema in
    /// Documentation~/particle-config.schema.json) with Newtonsoft.Json. Every problem is reported with its JSON path and
    /// line/column; unknown properties, zero-length sticks and ignored stiffness are warnings. Never throws for bad content.
    /// A stick's model: its own "compliance" selects XPBD and its own "stiffness" PBD; when it gives both, compliance wins
    /// (warning); when it gives neither, the "defaults" decide by the same rule; with neither there, XPBD with compliance 0.
    /// <para>
    /// The text is streamed with a <see cref="JsonTextReader"/> (no token tree), so a large body reads in memory close to
    /// the size of its particles and sticks. The root's properties may come in any order. Messages are in document order;
    /// one problem gives one error: a stick naming a particle that was rejected is skipped with a warning naming that
    /// particle, and a bad default is reported once, at "defaults".
    /// </para>
    /// </summary>
    public static class ParticleConfigReader
    {
        public const string Format = "openpbd-softbody";
        public const int Version = 1;

        static readonly string[] RootKeys = { "format", "version", "solver", "defaults", "particles", "sticks", "colliders" };

        /// <summary>
        /// Texts of at least this many bytes (characters, for <see cref="Read(string, string)"/>) are tokenized by
        /// Newtonsoft's reader on a second thread, a few thousand tokens ahead, while the calling thread builds the
        /// configuration: a large body loads in about the tokenizer's time instead of the sum of the two. The result,
        /// messages included, is the same either way, and progress is reported on the calling thread. 0: always;
        /// <see cref="long.MaxValue"/>: never. Where threads cannot be started (WebGL), the calling thread tokenizes.
        /// A <see cref="TextReader"/> given to <see cref="Read(TextReader, string, long)"/> is then read on that second
        /// thread: it must not need the calling thread (a Unity API) nor block for long (a read that stops early waits for
        /// the tokenizer's current chunk).
        /// </summary>
        public static long BackgroundTokenizerBytes { get; set; } = 4L << 20;

        const string Expected = "expected a JSON object {\"format\": \"openpbd-softbody\", \"version\": 1, \"particles\": [...], ...}";

        /// <summary>
        /// Reads the file at <paramref name="path"/>. <paramref name="progress"/>, when given, is called with the bytes read
        /// so far and the file's size, at most once per megabyte, and once at the end of a read that reached the end.
        /// </summary>
        public static ConfigReadResult ReadFile(string path, Action<long, long> progress = null)
        {
            try
            {
                using var stream = new FileStream(path, FileMode.Open, FileAccess.Read, FileShare.Read, 1 << 16, FileOptions.SequentialScan);
                using var text = new StreamReader(stream, Encoding.UTF8, true, 1 << 16);
                return Read(text, path, stream.Length, () => stream.Position, progress);
            }
            catch (Exception e) when (e is IOException || e is UnauthorizedAccessException || e is ArgumentException || e is NotSupportedException)
            {
                // An empty or malformed path (ArgumentException, NotSupportedException) is a message like a missing file.
                var messages = new ConfigMessages(path);
                messages.Error("", 0, 0, string.IsNullOrWhiteSpace(path) ? "the path is empty" : "cannot read file: " + e.Message);
                return messages.Result(null);
            }
        }

        public static ConfigReadResult Read(string json, string source = "<json>")
        {
            json ??= "";
            return Read(new StringReader(json), source, json.Length, null, null);
        }

        /// <summary>
        /// Reads from <paramref name="text"/> (a stream's reader, say), which is closed afterwards. <paramref name="size"/> is
        /// its length in bytes or characters when known (0 otherwise): it decides whether a second thread tokenizes
        /// (<see cref="BackgroundTokenizerBytes"/>), in which case <paramref name="text"/> is read on that thread. Bad
        /// content gives messages, as everywhere here; an exception the reader itself throws (an IOException) reaches the
        /// caller, on the calling thread, after the reader was closed.
        /// </summary>
        public static ConfigReadResult Read(TextReader text, string source, long size)
        {
            if (text == null) throw new ArgumentNullException(nameof(text));
            return Read(text, source, size, null, null);
        }

        static ConfigReadResult Read(TextReader text, string source, long size, Func<long> bytesRead, Action<long, long> progress)
        {
            var messages = new ConfigMessages(source);
            var config = new ParticleConfig { Solver = OpenPbd.Solver.SolverSettings.Default };
            using (var cursor = new JsonCursor(text, size, bytesRead, progress, Names, size >= BackgroundTokenizerBytes))
            {
                try { ReadRoot(cursor, messages, config); }
                catch (Exception e) when (JsonCursor.IsSyntaxError(e))
                {
                    var syntax = cursor.Located(e);
                    messages.Error(syntax.Path, syntax.Line, syntax.Column, syntax.Message);
                }
            }
            return messages.Result(config);
        }

        /// <summary>The property names the reader knows, so that reading them allocates no string.</summary>
        static readonly DefaultJsonNameTable Names = NameTable();

        static DefaultJsonNameTable NameTable()
        {
            var table = new DefaultJsonNameTable();
            foreach (var keys in new[] { RootKeys, ConfigSections.SolverKeys, ConfigSections.DefaultKeys, ConfigSections.ColliderKeys, ParticleGraphReader.Keys })
                foreach (var key in keys)
                    table.Add(key);
            return table;
        }

        static void ReadRoot(JsonCursor cursor, ConfigMessages messages, ParticleConfig config)
        {
            if (!cursor.Read())
            {
                string what = cursor.TextWasEmpty ? "the file is empty" : cursor.SawComment ? "the file holds only comments and whitespace" : "the file holds only whitespace";
                messages.Error("", Math.Max(cursor.Line, 1), Math.Max(cursor.Column, 1), what + ": " + Expected);
                return;
            }
            if (cursor.Token != JsonToken.StartObject)
            {
                messages.Error("", cursor.Line, cursor.Column, $"the root must be an object, got {JsonCursor.Describe(cursor.Token, cursor.Value)}: {Expected}");
                return;
            }

            var root = new JsonObjectBuffer(RootKeys, messages);
            root.Begin(cursor, "");
            var graph = new ParticleGraphReader(config, messages);
            var defaults = ConfigDefaults.None;
            bool particlesUsable = false;
            while (root.NextProperty(out int key))
            {
                string name = RootKeys[key];
                var token = cursor.Token;
                bool isObject = token == JsonToken.StartObject, isArray = token == JsonToken.StartArray, isNull = token == JsonToken.Null;
                switch (name)
                {
                    case "solver":
                    case "defaults":
                        if (!isObject)
                        {
                            if (!isNull) root.Error(name, $"{name} must be an object");
                            cursor.Skip(messages);
                            break;
                        }
                        var section = new JsonObjectBuffer(name == "solver" ? ConfigSections.SolverKeys : ConfigSections.DefaultKeys, messages);
                        section.Begin(cursor, name);
                        section.ReadAll();
                        if (name == "defaults") defaults = ConfigSections.Defaults(section);
                        else
                        {
                            config.Solver = ConfigSections.Solver(section);
                            config.Collision = ConfigSections.Collision(section);
                        }
                        break;
                    case "particles":
                    case "sticks":
                    case "colliders":
                        if (!isArray)
                        {
                            if (!isNull) root.Error(name, $"{name} must be an array, got {JsonCursor.Describe(token, cursor.Value)}");
                            if (name == "particles") graph.ParticlesUnusable();
                            cursor.Skip(messages);
                            break;
                        }
                        var at = root[name];
                        if (name == "particles") { graph.ReadParticles(cursor, at.Line, at.Column); particlesUsable = true; }
                        else if (name == "sticks") graph.ReadSticks(cursor);
                        else ConfigSections.Colliders(cursor, messages, config);
                        break;
                    default:
                        root.Buffer(key);
                        break;
                }
            }
            int endLine = cursor.Line, endColumn = cursor.Column;

            var format = root.String("format", true);
            if (format != null && format != Format) root.Error("format", $"format must be \"{Format}\", got \"{JsonCursor.Cut(format)}\"");
            var version = root.Int("version", true);
            if (version.HasValue && version.Value != Version) root.Error("version", $"version {version} is not supported (this reader reads {Version})");
            if (!root.Has("particles")) root.Error(null, "missing required \"particles\"");
            graph.Finish(defaults, particlesUsable);

            try
            {
                if (cursor.Read()) messages.Error(cursor.Path, cursor.Line, cursor.Column, $"content after the root object, which ends at line {endLine}, column {endColumn}");
            }
            catch (Exception e) when (JsonCursor.IsSyntaxError(e))
            {
                var syntax = cursor.Located(e);
                messages.Error("", syntax.Line, syntax.Column, $"content after the root object, which ends at line {endLine}, column {endColumn}");
            }
        }
    }
}
