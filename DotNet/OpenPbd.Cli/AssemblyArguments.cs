using System.Collections.Generic;
using System.Linq;
using System.Text.Json;
using OpenPbd.IO;
using OpenPbd.JBeam;

namespace OpenPbd.Cli
{
    /// <summary>
    /// The JBeam assembly options of inspect and simulate: --part NAME (the root part), --config FILE.pc (a BeamNG vehicle
    /// configuration: its "parts" and "vars") and --slot SLOT=PART, repeatable, applied after the configuration (PART ""
    /// empties the slot).
    /// </summary>
    static class AssemblyArguments
    {
        public static readonly string[] Names = { "part", "config", "slot" };

        /// <summary>Reads <paramref name="path"/> with the options of <paramref name="o"/>; the configuration's messages come first.</summary>
        public static BodyReadResult Read(string path, Options o)
        {
            if (string.IsNullOrWhiteSpace(path)) throw new UsageException("the file path is empty");
            if (o.String("config") is string empty && string.IsNullOrWhiteSpace(empty)) throw new UsageException("--config needs a .pc file path");
            var options = new JBeamAssemblyOptions();
            var warnings = new List<ConfigMessage>();
            var errors = new List<ConfigMessage>();
            if (o.String("config") is string pc)
            {
                var read = JBeamConfiguration.ReadFile(pc);
                options = read.Options;
                warnings.AddRange(read.Warnings);
                errors.AddRange(read.Errors);
            }
            foreach (var s in o.All("slot"))
            {
                int eq = s.IndexOf('=');
                if (eq <= 0) throw new UsageException($"--slot takes SLOT=PART (PART empty to empty the slot), got '{s}'");
                options.SetSlot(s.Substring(0, eq), s.Substring(eq + 1), new JBeamLocation { Source = "--slot " + s });
            }
            if (o.String("part") is string part)
            {
                if (part.Length == 0) throw new UsageException("--part needs a part name");
                options.RootPart = part;
                options.RootOrigin = new JBeamLocation { Source = "--part " + part };
            }
            BodyReadResult body;
            using (var progress = new Progress()) body = BodyReader.ReadPath(path, options, progress.Bytes("loading " + path));
            if (!options.IsEmpty && BodyReader.FormatOf(path) == BodyFormat.Json)
                warnings.Add(new ConfigMessage(path, 0, 0, "--part, --config and --slot choose JBeam parts; a JSON particle configuration has none, so they are ignored"));
            body.Warnings.InsertRange(0, warnings);
            body.Errors.InsertRange(0, errors);
            return body;
        }

        /// <summary>Writes the assembly options given in <paramref name="o"/> into the open object: "part" and "config" as strings, "slot" as every SLOT=PART in order.</summary>
        public static void Write(Utf8JsonWriter json, Options o)
        {
            if (o.String("part") is string part) json.WriteString("part", part);
            if (o.String("config") is string config) json.WriteString("config", config);
            if (o.All("slot").Count == 0) return;
            json.WriteStartArray("slot");
            foreach (var s in o.All("slot")) json.WriteStringValue(s);
            json.WriteEndArray();
        }

        public static string[] With(params string[] names) => names.Concat(Names).ToArray();
    }
}
