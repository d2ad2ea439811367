using System;
using System.Collections.Generic;
using System.IO;
using OpenPbd.JBeam;

namespace OpenPbd.IO
{
    /// <summary>
    /// What reading a body produced: the configuration, the warnings and the errors. Use it only when
    /// <see cref="Succeeded"/>; after errors a JSON read has no configuration and a JBeam read keeps what could be read
    /// (BeamNG's loader is just as forgiving), for inspection.
    /// </summary>
    public sealed class BodyReadResult
    {
        public ParticleConfig Config;
        /// <summary>The JBeam model behind <see cref="Config"/> (triangles, parts, raw sections), when read from JBeam.</summary>
        public JBeamModel JBeamModel;
        public readonly List<ConfigMessage> Warnings = new List<ConfigMessage>();
        public readonly List<ConfigMessage> Errors = new List<ConfigMessage>();
        public bool Succeeded => Errors.Count == 0 && Config != null && Config.Particles.Count > 0;
    }

    /// <summary>Reads a body from either format, from text or from a path (a .jbeam file, a folder of them, or a .json file).</summary>
    public static class BodyReader
    {
        public static BodyFormat FormatOf(string path) =>
            Directory.Exists(path) || path.EndsWith(".jbeam", StringComparison.OrdinalIgnoreCase) ? BodyFormat.JBeam : BodyFormat.Json;

        /// <summary>
        /// Reads <paramref name="path"/>; a JBeam body is assembled with <paramref name="options"/> (null: BeamNG's
        /// defaults; ignored for JSON). A JSON file's read reports (bytes read, file size) to <paramref name="progress"/>, a
        /// JBeam read (bytes of the .jbeam files parsed, their total) after each file.
        /// </summary>
        public static BodyReadResult ReadPath(string path, JBeamAssemblyOptions options = null, Action<long, long> progress = null)
        {
            if (FormatOf(path) == BodyFormat.Json) return FromJson(ParticleConfigReader.ReadFile(path, progress));
            if (!Directory.Exists(path) && !File.Exists(path))
            {
                var missing = new BodyReadResult();
                missing.Errors.Add(new ConfigMessage(path, 0, 0, "no such file or folder"));
                return missing;
            }
            return FromJBeam(JBeamLoader.LoadPath(path, options, progress), path);
        }

        public static BodyReadResult ReadText(string text, string source, BodyFormat format, JBeamAssemblyOptions options = null) =>
            format == BodyFormat.Json
                ? FromJson(ParticleConfigReader.Read(text, source))
                : FromJBeam(JBeamLoader.Load(new[] { new KeyValuePair<string, string>(source, text) }, options), source);

        static BodyReadResult FromJson(ConfigReadResult read)
        {
            // (JBeam assembly options do not apply to a JSON particle configuration.)
            var result = new BodyReadResult { Config = read.Config };
            foreach (var e in read.Errors) result.Errors.Add(e);
            foreach (var w in read.Warnings) result.Warnings.Add(w);
            return result;
        }


        static BodyReadResult FromJBeam(JBeamLoadResult loaded, string source)
        {
            var config = JBeamMapping.ToParticleConfig(loaded);
            var result = new BodyReadResult { JBeamModel = loaded.Model };
            foreach (var e in loaded.Errors) result.Errors.Add(e);
            foreach (var w in loaded.Warnings) result.Warnings.Add(w);
            if (config.Particles.Count == 0 && result.Errors.Count == 0)
                result.Errors.Add(JBeamAssembly.NoNodes(loaded.Model, source));
            result.Config = config;
            return result;
        }

    }
}
