using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Text.Json;
using OpenPbd.Dynamics;
using OpenPbd.IO;
using OpenPbd.JBeam;
using Unity.Mathematics;

namespace OpenPbd.Cli
{
    /// <summary>
    /// openpbd inspect: what a JBeam file, folder or JSON configuration holds, and what its loader reported. For JBeam: every
    /// part with its slotType, slots and rows as written, before any resolution; then what was assembled (root, parts,
    /// slots) and dropped (unused parts, empty slots, duplicate nodes, beams and triangles without their nodes).
    /// </summary>
    static class InspectCommand
    {
        public static int Run(IEnumerable<string> args)
        {
            var o = new Options(args, new[] { "json" }, AssemblyArguments.Names);
            bool json = o.Flag("json");
            if (o.Positional.Count != 1) throw new UsageException("inspect takes one file or folder");
            var body = AssemblyArguments.Read(o.Positional[0], o);
            var model = body.JBeamModel;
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
                    if (model != null) JBeamJson(w, model);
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
                if (model != null) JBeamText(model);
                if (parts.Count > 0) Console.WriteLine($"assembled   {parts.Count}: {string.Join(", ", parts)}");
                Console.WriteLine($"nodes       {particles}   pins {c?.Pins.Count ?? 0}   mass {mass:G6} kg");
                Console.WriteLine($"beams       {body.JBeamModel?.Beams.Count ?? c?.Sticks.Count ?? 0} -> sticks {c?.Sticks.Count ?? 0}: {string.Join(", ", kinds.Select(k => $"{k.Key} {k.Value}"))}");
                Console.WriteLine($"triangles   {triangles}");
                if (particles > 0) Console.WriteLine($"bounds      {Point(min)} .. {Point(max)} (Unity axes, m)");
                Console.WriteLine($"warnings    {body.Warnings.Count}");
                foreach (var m in body.Warnings) Console.WriteLine("  " + m);
                Console.WriteLine($"errors      {body.Errors.Count}");
                foreach (var m in body.Errors) Console.WriteLine("  " + m);
            }
            return body.Errors.Count == 0 ? 0 : 1;
        }

        static string Rows(JBeamPart p) => $"{p.NodeRows} nodes, {p.BeamRows} beams, {p.TriangleRows} triangles, {p.QuadRows} quads";

        static string Slot(JBeamSlot s) =>
            s.Name + (s.AllowTypes.Count == 1 && s.AllowTypes[0] == s.Name && s.DenyTypes.Count == 0 ? "" : $" (takes {string.Join("|", s.AllowTypes)}{(s.DenyTypes.Count > 0 ? ", not " + string.Join("|", s.DenyTypes) : "")})") +
            " -> " + (s.Default.Length == 0 ? "(empty)" : s.Default);

        static string Reason(JBeamSlotFill fill) => fill switch
        {
            JBeamSlotFill.Default => "default",
            JBeamSlotFill.Configured => "configured",
            JBeamSlotFill.EmptyByDefault => "no default",
            JBeamSlotFill.EmptyByConfiguration => "emptied by the configuration",
            JBeamSlotFill.EmptyNotLoaded => "part not loaded",
            JBeamSlotFill.EmptyAlreadyUsed => "part already assembled",
            JBeamSlotFill.EmptyDenied => "default part denied by denyTypes",
            _ => fill.ToString(),
        };

        /// <summary>The parts as written, then the assembly: root, filled and empty slots, unused parts, drops.</summary>
        static void JBeamText(JBeamModel model)
        {
            Console.WriteLine($"parts in the files  {model.Parts.Count} (rows as written)");
            foreach (var p in model.Parts)
            {
                Console.WriteLine($"  {p.Name}   slotType {(p.SlotTypes.Count == 0 ? "(none)" : string.Join("|", p.SlotTypes))}   {Rows(p)}   {p.Source}({p.Raw?.Line ?? 0},{p.Raw?.Column ?? 0})");
                foreach (var s in p.SlotDefinitions) Console.WriteLine($"    slot {Slot(s)}");
            }
            Console.WriteLine($"rows total  {model.Parts.Sum(p => p.NodeRows)} nodes, {model.Parts.Sum(p => p.BeamRows)} beams, {model.Parts.Sum(p => p.TriangleRows)} triangles, {model.Parts.Sum(p => p.QuadRows)} quads");
            if (model.ConfigurationFiles.Count > 0) Console.WriteLine($"configurations found (give one with --config): {string.Join(", ", model.ConfigurationFiles)}");
            Console.WriteLine($"root        {model.Root?.Name ?? "(none)"}");
            foreach (var s in model.ResolvedSlots)
                Console.WriteLine($"  {s.Owner}.{s.Slot} -> {(s.IsEmpty ? "(empty: " + Reason(s.Fill) + (string.IsNullOrEmpty(s.Wanted) ? "" : $", \"{s.Wanted}\"") + ")" : s.Part + " (" + Reason(s.Fill) + ")")}");
            if (model.UnusedParts.Count > 0) Console.WriteLine($"unused      {model.UnusedParts.Count}: {string.Join(", ", model.UnusedParts.Select(p => p.Name))}");
            Console.WriteLine($"dropped     {model.DuplicateNodes} duplicate nodes, {model.NodesWithoutPosition} nodes without position, {model.DroppedBeams} beams, {model.DroppedTriangles} triangles");
        }

        static void RowsJson(Utf8JsonWriter w, string name, int nodes, int beams, int triangles, int quads)
        {
            w.WriteStartObject(name);
            w.WriteNumber("nodes", nodes);
            w.WriteNumber("beams", beams);
            w.WriteNumber("triangles", triangles);
            w.WriteNumber("quads", quads);
            w.WriteEndObject();
        }

        static void Strings(Utf8JsonWriter w, string name, IEnumerable<string> values)
        {
            w.WriteStartArray(name);
            foreach (var v in values) w.WriteStringValue(v);
            w.WriteEndArray();
        }

        static void JBeamJson(Utf8JsonWriter w, JBeamModel model)
        {
            w.WriteStartArray("partsInFiles");
            foreach (var p in model.Parts)
            {
                w.WriteStartObject();
                w.WriteString("name", p.Name);
                if (p.SlotType == null) w.WriteNull("slotType"); else w.WriteString("slotType", p.SlotType);
                Strings(w, "slotTypes", p.SlotTypes);
                w.WriteString("file", p.Source);
                w.WriteNumber("line", p.Raw?.Line ?? 0);
                w.WriteNumber("column", p.Raw?.Column ?? 0);
                w.WriteStartArray("slots");
                foreach (var s in p.SlotDefinitions)
                {
                    w.WriteStartObject();
                    w.WriteString("name", s.Name);
                    Strings(w, "allowTypes", s.AllowTypes);
                    Strings(w, "denyTypes", s.DenyTypes);
                    w.WriteString("default", s.Default);
                    w.WriteEndObject();
                }
                w.WriteEndArray();
                RowsJson(w, "rows", p.NodeRows, p.BeamRows, p.TriangleRows, p.QuadRows);
                w.WriteEndObject();
            }
            w.WriteEndArray();
            RowsJson(w, "rowsTotal", model.Parts.Sum(p => p.NodeRows), model.Parts.Sum(p => p.BeamRows), model.Parts.Sum(p => p.TriangleRows), model.Parts.Sum(p => p.QuadRows));
            Strings(w, "configurationsFound", model.ConfigurationFiles);
            w.WriteStartObject("resolved");
            if (model.Root == null) w.WriteNull("root"); else w.WriteString("root", model.Root.Name);
            Strings(w, "parts", model.AssembledParts.Select(p => p.Name));
            w.WriteStartArray("slots");
            foreach (var s in model.ResolvedSlots.Where(s => !s.IsEmpty))
            {
                w.WriteStartObject();
                w.WriteString("part", s.Owner);
                w.WriteString("slot", s.Slot);
                w.WriteString("holds", s.Part);
                w.WriteString("by", Reason(s.Fill));
                w.WriteEndObject();
            }
            w.WriteEndArray();
            w.WriteNumber("nodes", model.Nodes.Count);
            w.WriteNumber("beams", model.Beams.Count);
            w.WriteNumber("triangles", model.Triangles.Count);
            w.WriteEndObject();
            w.WriteStartObject("dropped");
            Strings(w, "unusedParts", model.UnusedParts.Select(p => p.Name));
            w.WriteStartArray("emptySlots");
            foreach (var s in model.ResolvedSlots.Where(s => s.IsEmpty))
            {
                w.WriteStartObject();
                w.WriteString("part", s.Owner);
                w.WriteString("slot", s.Slot);
                w.WriteString("wanted", s.Wanted ?? "");
                w.WriteString("reason", Reason(s.Fill));
                w.WriteEndObject();
            }
            w.WriteEndArray();
            w.WriteNumber("duplicateNodes", model.DuplicateNodes);
            w.WriteNumber("nodesWithoutPosition", model.NodesWithoutPosition);
            w.WriteNumber("beams", model.DroppedBeams);
            w.WriteNumber("triangles", model.DroppedTriangles);
            w.WriteEndObject();
        }

        static string Point(float3 p) => FormattableString.Invariant($"({p.x:G6}, {p.y:G6}, {p.z:G6})");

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
