using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Text.Json;
using OpenPbd.Dynamics;
using OpenPbd.IO;
using Unity.Mathematics;

namespace OpenPbd.Cli
{
    /// <summary>openpbd inspect: what a JBeam file, folder or JSON configuration holds, and what its loader reported.</summary>
    static class InspectCommand
    {
        public static int Run(IEnumerable<string> args)
        {
            var list = args.ToList();
            bool json = list.Remove("--json");
            var o = new Options(list);
            if (o.Positional.Count != 1) throw new UsageException("inspect takes one file or folder");
            var body = BodyReader.ReadPath(o.Positional[0]);
            var c = body.Config;
            var parts = body.JBeamModel?.AssembledParts.Select(p => p.Name).ToList() ?? new List<string>();
            int triangles = body.JBeamModel?.Triangles.Count ?? 0;
            var kinds = new SortedDictionary<string, int>();
            double mass = 0;
            float3 min = float.PositiveInfinity, max = float.NegativeInfinity;
            if (c != null)
            {
                foreach (var s in c.Sticks)
                {
                    string key = s.Model == StickModel.Damper ? "Damper" : s.Model == StickModel.Pbd ? "Pbd" + s.Kind : s.Kind.ToString();
                    kinds[key] = kinds.TryGetValue(key, out int n) ? n + 1 : 1;
                }
                foreach (var p in c.Particles)
                {
                    mass += p.Mass;
                    min = math.min(min, p.Position);
                    max = math.max(max, p.Position);
                }
            }
            int particles = c?.Particles.Count ?? 0;
            if (json)
            {
                var stream = new MemoryStream();
                using (var w = new Utf8JsonWriter(stream, new JsonWriterOptions { Indented = true, Encoder = System.Text.Encodings.Web.JavaScriptEncoder.UnsafeRelaxedJsonEscaping }))
                {
                    w.WriteStartObject();
                    w.WriteString("path", o.Positional[0]);
                    w.WriteStartArray("parts");
                    foreach (var p in parts) w.WriteStringValue(p);
                    w.WriteEndArray();
                    w.WriteNumber("nodes", particles);
                    w.WriteNumber("beams", body.JBeamModel?.Beams.Count ?? c?.Sticks.Count ?? 0);
                    w.WriteNumber("sticks", c?.Sticks.Count ?? 0);
                    w.WriteStartObject("sticksByKind");
                    foreach (var k in kinds) w.WriteNumber(k.Key, k.Value);
                    w.WriteEndObject();
                    w.WriteNumber("pins", c?.Pins.Count ?? 0);
                    w.WriteNumber("triangles", triangles);
                    w.WriteNumber("mass", mass);
                    if (particles > 0)
                    {
                        w.WriteStartArray("boundsMin"); w.WriteNumberValue(min.x); w.WriteNumberValue(min.y); w.WriteNumberValue(min.z); w.WriteEndArray();
                        w.WriteStartArray("boundsMax"); w.WriteNumberValue(max.x); w.WriteNumberValue(max.y); w.WriteNumberValue(max.z); w.WriteEndArray();
                    }
                    Messages(w, "warnings", body.Warnings);
                    Messages(w, "errors", body.Errors);
                    w.WriteEndObject();
                }
                Console.Out.WriteLine(System.Text.Encoding.UTF8.GetString(stream.ToArray()));
            }
            else
            {
                Console.WriteLine($"path        {o.Positional[0]}");
                if (parts.Count > 0) Console.WriteLine($"parts       {parts.Count}: {string.Join(", ", parts)}");
                Console.WriteLine($"nodes       {particles}   pins {c?.Pins.Count ?? 0}   mass {mass:G6} kg");
                Console.WriteLine($"beams       {body.JBeamModel?.Beams.Count ?? c?.Sticks.Count ?? 0} -> sticks {c?.Sticks.Count ?? 0}: {string.Join(", ", kinds.Select(k => $"{k.Key} {k.Value}"))}");
                Console.WriteLine($"triangles   {triangles}");
                if (particles > 0) Console.WriteLine($"bounds      {min} .. {max} (Unity axes, m)");
                Console.WriteLine($"warnings    {body.Warnings.Count}");
                foreach (var m in body.Warnings) Console.WriteLine("  " + m);
                Console.WriteLine($"errors      {body.Errors.Count}");
                foreach (var m in body.Errors) Console.WriteLine("  " + m);
            }
            return body.Errors.Count == 0 ? 0 : 1;
        }

        static void Messages(Utf8JsonWriter w, string name, List<ConfigMessage> messages)
        {
            w.WriteStartArray(name);
            foreach (var m in messages)
            {
                w.WriteStartObject();
                w.WriteString("file", m.Source);
                w.WriteNumber("line", m.Line);
                w.WriteNumber("column", m.Column);
                w.WriteString("message", string.IsNullOrEmpty(m.Path) ? m.Message : m.Path + ": " + m.Message);
                w.WriteEndObject();
            }
            w.WriteEndArray();
        }
    }
}
