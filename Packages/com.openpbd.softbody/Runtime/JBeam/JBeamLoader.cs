using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using OpenPbd.IO;

namespace OpenPbd.JBeam
{
    /// <summary>
    /// Loads JBeam files as BeamNG does: every part of every file is read; parts with slotType "main" (or, when there is
    /// none, every part) are assembled with the child parts their "slots"/"slots2" tables select by default; then node ids
    /// are resolved across parts and files: a duplicate node id keeps the last node (warning) and a beam or triangle whose
    /// node is missing is dropped (warning naming the ids), as BeamNG drops it. Never throws for bad content.
    /// </summary>
    public static class JBeamLoader
    {
        /// <summary>A .jbeam file, or every .jbeam file under a folder (a vehicle folder).</summary>
        public static JBeamLoadResult LoadPath(string path)
        {
            if (Directory.Exists(path))
                return LoadFiles(Directory.GetFiles(path, "*.jbeam", SearchOption.AllDirectories).OrderBy(f => f, StringComparer.Ordinal));
            return LoadFiles(new[] { path });
        }

        public static JBeamLoadResult LoadFiles(IEnumerable<string> paths)
        {
            var sources = new List<KeyValuePair<string, string>>();
            var unreadable = new List<ConfigMessage>();
            foreach (var path in paths)
            {
                try { sources.Add(new KeyValuePair<string, string>(path, File.ReadAllText(path))); }
                catch (Exception e) when (e is IOException || e is UnauthorizedAccessException)
                {
                    unreadable.Add(new ConfigMessage(path, 0, 0, "cannot read file: " + e.Message));
                }
            }
            var result = Load(sources);
            result.Errors.InsertRange(0, unreadable);
            return result;
        }

        /// <summary>Loads texts given as (source name, text).</summary>
        public static JBeamLoadResult Load(IEnumerable<KeyValuePair<string, string>> sources)
        {
            var result = new JBeamLoadResult { Model = new JBeamModel() };
            var byName = new Dictionary<string, JBeamPart>();
            foreach (var source in sources)
            {
                var root = JBeamParser.Parse(source.Value, source.Key, result.Warnings, result.Errors);
                foreach (var member in root.Members)
                {
                    if (member.Value.Kind != JBeamValueKind.Object)
                    {
                        result.Warnings.Add(new ConfigMessage(source.Key, member.Value.Line, member.Value.Column, $"\"{member.Key}\" is not a part (an object); ignored"));
                        continue;
                    }
                    var part = ReadPart(member.Key, member.Value, source.Key, result.Warnings);
                    if (byName.TryGetValue(part.Name, out var earlier))
                    {
                        result.Warnings.Add(new ConfigMessage(source.Key, member.Value.Line, member.Value.Column, $"part \"{part.Name}\" is also defined in {earlier.Source}; the last one is used"));
                        result.Model.Parts.Remove(earlier);
                    }
                    byName[part.Name] = part;
                    result.Model.Parts.Add(part);
                }
            }
            Assemble(result, byName);
            return result;
        }

        static JBeamPart ReadPart(string name, JBeamValue value, string source, List<ConfigMessage> warnings)
        {
            var part = new JBeamPart { Name = name, Source = source, Raw = value };
            foreach (var section in value.Members)
            {
                var v = section.Value;
                switch (section.Key)
                {
                    case "slotType": part.SlotType = JBeamValues.Text(v); break;
                    case "nodes":
                        foreach (var row in JBeamTable.Read(v, "nodes", source, warnings))
                        {
                            part.NodeRows++;
                            var id = JBeamValues.Text(Cell(row, "id"));
                            if (string.IsNullOrEmpty(id)) { warnings.Add(At(source, row, "node row without an id; skipped")); continue; }
                            part.Nodes.Add(new JBeamNode { Id = id, Options = row.Cells, Location = Where(source, name, row) });
                        }
                        break;
                    case "beams":
                        foreach (var row in JBeamTable.Read(v, "beams", source, warnings))
                        {
                            part.BeamRows++;
                            string a = JBeamValues.Text(Cell(row, "id1")), b = JBeamValues.Text(Cell(row, "id2"));
                            if (string.IsNullOrEmpty(a) || string.IsNullOrEmpty(b)) { warnings.Add(At(source, row, "beam row without two node ids; skipped")); continue; }
                            part.Beams.Add(new JBeamBeam { Id1 = a, Id2 = b, Options = row.Cells, Location = Where(source, name, row) });
                        }
                        break;
                    case "triangles":
                        foreach (var row in JBeamTable.Read(v, "triangles", source, warnings))
                        {
                            part.TriangleRows++;
                            AddTriangle(part, row, source, name, "id1", "id2", "id3", warnings);
                        }
                        break;
                    case "quads":
                        foreach (var row in JBeamTable.Read(v, "quads", source, warnings))
                        {
                            part.QuadRows++;
                            AddTriangle(part, row, source, name, "id1", "id2", "id3", warnings);
                            AddTriangle(part, row, source, name, "id3", "id4", "id1", warnings);
                        }
                        break;
                    case "slots":
                    case "slots2":
                        foreach (var row in JBeamTable.Read(v, section.Key, source, warnings))
                        {
                            string type = JBeamValues.Text(Cell(row, section.Key == "slots" ? "type" : "name"));
                            string def = JBeamValues.Text(Cell(row, "default"));
                            if (!string.IsNullOrEmpty(type)) part.Slots.Add(new KeyValuePair<string, string>(type, def ?? ""));
                        }
                        break;
                    case "variables":
                        foreach (var row in JBeamTable.Read(v, "variables", source, warnings))
                        {
                            string variable = JBeamValues.Text(Cell(row, "name"));
                            var values = new JBeamValues(part.Variables, warnings);
                            if (!string.IsNullOrEmpty(variable)) part.Variables[variable] = values.Number(row.Cells, "default", 0, source);
                        }
                        break;
                    default:
                        part.OtherSections[section.Key] = v;
                        break;
                }
            }
            return part;
        }

        static JBeamValue Cell(JBeamTable.Row row, string key) => row.Cells.TryGetValue(key, out var v) ? v : null;

        static JBeamLocation Where(string source, string part, JBeamTable.Row row) =>
            new JBeamLocation { Source = source, Part = part, Line = row.Value.Line, Column = row.Value.Column };

        static ConfigMessage At(string source, JBeamTable.Row row, string message) => new ConfigMessage(source, row.Value.Line, row.Value.Column, message);

        static void AddTriangle(JBeamPart part, JBeamTable.Row row, string source, string name, string k1, string k2, string k3, List<ConfigMessage> warnings)
        {
            string a = JBeamValues.Text(Cell(row, k1)), b = JBeamValues.Text(Cell(row, k2)), c = JBeamValues.Text(Cell(row, k3));
            if (string.IsNullOrEmpty(a) || string.IsNullOrEmpty(b) || string.IsNullOrEmpty(c)) { warnings.Add(At(source, row, "triangle row without three node ids; skipped")); return; }
            part.Triangles.Add(new JBeamTriangle { Id1 = a, Id2 = b, Id3 = c, Options = row.Cells, Location = Where(source, name, row) });
        }

        static void Assemble(JBeamLoadResult result, Dictionary<string, JBeamPart> byName)
        {
            var model = result.Model;
            var roots = model.Parts.Where(p => p.SlotType == "main").ToList();
            if (roots.Count == 0) roots = model.Parts.ToList();
            var chosen = new HashSet<JBeamPart>();
            void Choose(JBeamPart part)
            {
                if (!chosen.Add(part)) return;
                model.AssembledParts.Add(part);
                foreach (var slot in part.Slots)
                {
                    if (slot.Value.Length == 0) continue;
                    if (byName.TryGetValue(slot.Value, out var child)) Choose(child);
                    else result.Warnings.Add(new ConfigMessage(part.Source, part.Raw.Line, part.Raw.Column, $"slot \"{slot.Key}\" of part \"{part.Name}\": default part \"{slot.Value}\" is not loaded"));
                }
            }
            foreach (var root in roots) Choose(root);

            foreach (var part in model.AssembledParts)
                foreach (var v in part.Variables) model.Variables[v.Key] = v.Value;
            var values = new JBeamValues(model.Variables, result.Warnings);

            var nodeIndex = new Dictionary<string, int>();
            foreach (var part in model.AssembledParts)
                foreach (var node in part.Nodes)
                {
                    string src = node.Location.Source;
                    node.X = values.Number(node.Options, "posX", double.NaN, src);
                    node.Y = values.Number(node.Options, "posY", double.NaN, src);
                    node.Z = values.Number(node.Options, "posZ", double.NaN, src);
                    if (!IsFinite(node.X) || !IsFinite(node.Y) || !IsFinite(node.Z))
                    {
                        result.Warnings.Add(new ConfigMessage(src, node.Location.Line, node.Location.Column, $"node \"{node.Id}\" has no finite position; skipped"));
                        continue;
                    }
                    if (nodeIndex.TryGetValue(node.Id, out int existing))
                    {
                        var old = model.Nodes[existing];
                        result.Warnings.Add(new ConfigMessage(src, node.Location.Line, node.Location.Column, $"duplicate node id \"{node.Id}\" (also at {old.Location}); the last one is used"));
                        model.Nodes[existing] = node;
                    }
                    else
                    {
                        nodeIndex[node.Id] = model.Nodes.Count;
                        model.Nodes.Add(node);
                    }
                }
            foreach (var part in model.AssembledParts)
            {
                foreach (var beam in part.Beams)
                {
                    var missing = Missing(nodeIndex, beam.Id1, beam.Id2, null);
                    if (missing == null) model.Beams.Add(beam);
                    else result.Warnings.Add(new ConfigMessage(beam.Location.Source, beam.Location.Line, beam.Location.Column, $"beam {beam.Id1}-{beam.Id2} dropped: node {missing} does not exist"));
                }
                foreach (var t in part.Triangles)
                {
                    var missing = Missing(nodeIndex, t.Id1, t.Id2, t.Id3);
                    if (missing == null) model.Triangles.Add(t);
                    else result.Warnings.Add(new ConfigMessage(t.Location.Source, t.Location.Line, t.Location.Column, $"triangle {t.Id1}-{t.Id2}-{t.Id3} dropped: node {missing} does not exist"));
                }
            }
        }

        static string Missing(Dictionary<string, int> nodes, string a, string b, string c)
        {
            var missing = new List<string>();
            if (!nodes.ContainsKey(a)) missing.Add($"\"{a}\"");
            if (!nodes.ContainsKey(b)) missing.Add($"\"{b}\"");
            if (c != null && !nodes.ContainsKey(c)) missing.Add($"\"{c}\"");
            return missing.Count == 0 ? null : string.Join(" and ", missing);
        }

        static bool IsFinite(double d) => !double.IsNaN(d) && !double.IsInfinity(d);
    }
}
