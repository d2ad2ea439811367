using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using OpenPbd.IO;

namespace OpenPbd.JBeam
{
    /// <summary>
    /// Loads JBeam files as BeamNG does: every part of every file is read (with its rows as written), then one body is
    /// assembled from a root part and the parts its slots choose (<see cref="JBeamAssembly"/>, with the
    /// <see cref="JBeamAssemblyOptions"/> given: root part, a configuration's slot parts and variables). Never throws for
    /// bad content.
    /// </summary>
    public static class JBeamLoader
    {
        /// <summary>
        /// A .jbeam file, or a vehicle folder: every .jbeam file under it (subfolders that cannot be read are skipped; symbolic links and junctions, to files or folders, are not followed). A folder without .jbeam files is an error saying
        /// what it holds; its .json files (BeamNG's info and materials files, or particle configurations) are not read, with
        /// a warning; its .pc configurations are listed in <see cref="JBeamModel.ConfigurationFiles"/>, not applied.
        /// <paramref name="progress"/>, when given, is called as in <see cref="LoadFiles(IEnumerable{string}, JBeamAssemblyOptions, Action{long, long})"/>.
        /// </summary>
        public static JBeamLoadResult LoadPath(string path, JBeamAssemblyOptions options = null, Action<long, long> progress = null)
        {
            if (!Directory.Exists(path)) return LoadFiles(new[] { path }, options, progress);
            // One walk: subfolders that cannot be read are skipped (not the whole folder), and symbolic links and junctions
            // are not followed (a link back up would repeat every part ~40 times).
            string[] all;
            try { all = Directory.GetFiles(path, "*", FolderWalk).OrderBy(f => f, StringComparer.Ordinal).ToArray(); }
            catch (Exception e) when (e is IOException || e is UnauthorizedAccessException)
            {
                var unreadable = new JBeamLoadResult { Model = new JBeamModel() };
                unreadable.Errors.Add(new ConfigMessage(path, 0, 0, "cannot read folder: " + e.Message));
                return unreadable;
            }
            string[] Under(string extension) => all.Where(f => f.EndsWith(extension, StringComparison.OrdinalIgnoreCase)).ToArray();
            var jbeams = Under(".jbeam");
            var jsons = Under(".json");
            var configs = Under(".pc");
            if (jbeams.Length == 0)
            {
                var empty = new JBeamLoadResult { Model = new JBeamModel() };
                empty.Model.ConfigurationFiles.AddRange(configs);
                int others = all.Length - jsons.Length - configs.Length;
                string found = jsons.Length + configs.Length + others == 0 ? "it is empty"
                    : "found " + string.Join(", ", new[] { Count(jsons.Length, ".json file"), Count(configs.Length, ".pc configuration"), Count(others, "other file") }.Where(c => c != null));
                string hint = jsons.Length > 0 ? $"; a .json particle configuration is read on its own: give the file, e.g. {jsons[0]}" : "";
                empty.Errors.Add(new ConfigMessage(path, 0, 0, $"folder holds no .jbeam files (a folder is read as a JBeam vehicle folder: every .jbeam file under it); {found}{hint}"));
                return empty;
            }
            var result = LoadFiles(jbeams, options, progress);
            result.Model.ConfigurationFiles.AddRange(configs);
            if (jsons.Length > 0)
                result.Warnings.Add(new ConfigMessage(path, 0, 0, $"{Count(jsons.Length, ".json file")} not read ({string.Join(", ", jsons.Take(5).Select(Path.GetFileName))}{(jsons.Length > 5 ? ", ..." : "")}): " +
                                                                "a folder is read as a JBeam vehicle folder, whose .json files (info, materials) hold no nodes; give a .json particle configuration on its own"));
            result.SortMessages();
            return result;
        }

        /// <summary>Every file under a folder, skipping what cannot be read and not following links (reparse points).</summary>
        static readonly EnumerationOptions FolderWalk = new EnumerationOptions
        {
            RecurseSubdirectories = true, IgnoreInaccessible = true, AttributesToSkip = FileAttributes.ReparsePoint,
        };

        static string Count(int n, string what) => n == 0 ? null : n == 1 ? "1 " + what : $"{n} {what}s";

        public static JBeamLoadResult LoadFiles(IEnumerable<string> paths) => LoadFiles(paths, null);

        /// <summary>
        /// Loads the files at <paramref name="paths"/>. <paramref name="progress"/>, when given, is called once per file,
        /// after it is parsed, with the bytes of the files parsed so far and of all of them (the last call gives the total
        /// twice; a file that cannot be read counts as parsed).
        /// </summary>
        public static JBeamLoadResult LoadFiles(IEnumerable<string> paths, JBeamAssemblyOptions options, Action<long, long> progress = null)
        {
            var unreadable = new List<ConfigMessage>();
            var result = Load(Read(paths.ToArray(), unreadable, progress), options);
            result.Errors.InsertRange(0, unreadable);
            result.SortMessages();
            return result;
        }

        /// <summary>The texts of <paramref name="paths"/>, each read when the previous one has been parsed, which is when it reports progress.</summary>
        static IEnumerable<KeyValuePair<string, string>> Read(string[] paths, List<ConfigMessage> unreadable, Action<long, long> progress)
        {
            var sizes = new long[paths.Length];
            long total = 0, done = 0;
            if (progress != null)
                for (int i = 0; i < paths.Length; i++)
                    total += sizes[i] = Size(paths[i]);
            for (int i = 0; i < paths.Length; i++)
            {
                string text = null;
                try { text = File.ReadAllText(paths[i]); }
                catch (Exception e) when (e is IOException || e is UnauthorizedAccessException)
                {
                    unreadable.Add(new ConfigMessage(paths[i], 0, 0, "cannot read file: " + e.Message));
                }
                if (text != null) yield return new KeyValuePair<string, string>(paths[i], text);
                done += sizes[i];
                progress?.Invoke(done, total);
            }
        }

        static long Size(string path)
        {
            try { return new FileInfo(path).Length; }
            catch (Exception e) when (e is IOException || e is UnauthorizedAccessException) { return 0; }
        }

        /// <summary>Loads texts given as (source name, text).</summary>
        public static JBeamLoadResult Load(IEnumerable<KeyValuePair<string, string>> sources) => Load(sources, null);

        /// <summary>Loads texts given as (source name, text) and assembles them with <paramref name="options"/> (null: BeamNG's defaults).</summary>
        public static JBeamLoadResult Load(IEnumerable<KeyValuePair<string, string>> sources, JBeamAssemblyOptions options)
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
                        result.Warnings.Add(new ConfigMessage(source.Key, member.Value.Line, member.Value.Column, $"\"{JBeamParser.Truncate(member.Key)}\" is {JBeamParser.Describe(member.Value)}, not a part (an object); ignored"));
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
            JBeamAssembly.Assemble(result, options);
            result.SortMessages();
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
                    case "slotType":
                        Types(v, part.SlotTypes, $"part \"{name}\": slotType", source, warnings);
                        part.SlotType = part.SlotTypes.Count > 0 ? part.SlotTypes[0] : null;
                        break;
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
                    case "slots" when value["slots2"] != null:
                        // BeamNG's loader prefers slots2 when a part has both.
                        warnings.Add(new ConfigMessage(source, v.Line, v.Column, $"part \"{name}\" has both \"slots\" and \"slots2\": \"slots\" is ignored, as in BeamNG"));
                        break;
                    case "slots":
                    case "slots2":
                        foreach (var row in JBeamTable.Read(v, section.Key, source, warnings))
                        {
                            var slot = ReadSlot(row, section.Key == "slots2", source, name, warnings);
                            if (slot == null) { warnings.Add(At(source, row, $"{section.Key} row without a slot {(section.Key == "slots" ? "type" : "name")}; skipped")); continue; }
                            part.SlotDefinitions.Add(slot);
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

        /// <summary>A "slots" row [type, default, description] or a "slots2" row [name, allowTypes, denyTypes, default, description].</summary>
        static JBeamSlot ReadSlot(JBeamTable.Row row, bool slots2, string source, string part, List<ConfigMessage> warnings)
        {
            var nameCell = Cell(row, slots2 ? "name" : "type");
            string name = JBeamValues.Text(nameCell);
            if (string.IsNullOrEmpty(name)) return null;
            if (nameCell.Kind != JBeamValueKind.String)
                warnings.Add(new ConfigMessage(source, nameCell.Line, nameCell.Column,
                    $"part \"{part}\": slot {(slots2 ? "name" : "type")} {JBeamParser.Describe(nameCell)} is not a string; read as \"{JBeamParser.Truncate(name)}\""));
            var slot = new JBeamSlot
            {
                Name = name,
                Default = JBeamValues.Text(Cell(row, "default")) ?? "",
                Description = JBeamValues.Text(Cell(row, "description")) ?? "",
                Location = Where(source, part, row),
            };
            if (!slots2) slot.AllowTypes.Add(name);
            else
            {
                Types(Cell(row, "allowTypes"), slot.AllowTypes, $"part \"{part}\": slot \"{name}\" allowTypes", source, warnings);
                Types(Cell(row, "denyTypes"), slot.DenyTypes, $"part \"{part}\": slot \"{name}\" denyTypes", source, warnings);
            }
            return slot;
        }

        /// <summary>
        /// slotTypes written as a string or a list of strings (a part's "slotType", a slots2 row's allowTypes and
        /// denyTypes); a number is read as its text, warned.
        /// </summary>
        static void Types(JBeamValue v, List<string> into, string what, string source, List<ConfigMessage> warnings)
        {
            if (v == null || v.IsNull) return;
            foreach (var item in v.Kind == JBeamValueKind.Array ? v.Items : new List<JBeamValue> { v })
            {
                if (item.Kind == JBeamValueKind.Array || item.Kind == JBeamValueKind.Object)
                {
                    warnings.Add(new ConfigMessage(source, item.Line, item.Column, $"{what}: {JBeamParser.Describe(item)} is not a slot type; ignored"));
                    continue;
                }
                if (!(JBeamValues.Text(item) is string t) || t.Length == 0) continue;
                if (item.Kind != JBeamValueKind.String)
                    warnings.Add(new ConfigMessage(source, item.Line, item.Column, $"{what}: {JBeamParser.Describe(item)} is not a string; read as \"{JBeamParser.Truncate(t)}\""));
                into.Add(t);
            }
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
    }
}
