using System.Collections.Generic;
using System.IO;
using System.Linq;

namespace OpenPbd.PackageTool;

/// <summary>
/// .meta rules over asset roots: each visible asset has a meta, no meta is orphaned, each meta is well formed
/// (fileFormatVersion 2, a 32-hex guid, the importer of its type, folderAsset on folders), and GUIDs are unique
/// and random across all roots.
/// </summary>
public static class MetaRules
{
    public static List<Problem> Check(string repoRoot, IEnumerable<string> roots)
    {
        var problems = new List<Problem>();
        var guids = new Dictionary<string, List<string>>();
        foreach (var root in roots)
        {
            if (!Directory.Exists(root)) { problems.Add(new Problem("meta", Rel(repoRoot, root), "asset root is missing")); continue; }
            foreach (var asset in AssetTree.Assets(root))
            {
                var metaPath = asset + ".meta";
                if (!File.Exists(metaPath)) { problems.Add(new Problem("meta", Rel(repoRoot, asset), "has no .meta")); continue; }
                bool isFolder = Directory.Exists(asset);
                var meta = MetaFile.Parse(File.ReadAllText(metaPath));
                var where = Rel(repoRoot, metaPath);
                if (meta.FileFormatVersion != 2) problems.Add(new Problem("meta", where, "first line must be 'fileFormatVersion: 2'"));
                if (!MetaFile.IsWellFormedGuid(meta.Guid)) { problems.Add(new Problem("meta", where, $"guid '{meta.Guid}' is not 32 lowercase hex digits")); continue; }
                if (MetaFile.IsLowEntropy(meta.Guid)) problems.Add(new Problem("meta", where, $"guid {meta.Guid} is not a random uuid4: delete the .meta and let openpbd-package metas write a uuid4 one"));
                if (isFolder && !meta.FolderAsset) problems.Add(new Problem("meta", where, "folder meta lacks 'folderAsset: yes'"));
                if (!isFolder && meta.FolderAsset) problems.Add(new Problem("meta", where, "file meta says 'folderAsset: yes'"));
                var expected = Importers.For(asset, isFolder);
                if (meta.Importer != expected) problems.Add(new Problem("meta", where, $"importer block is '{meta.Importer}', expected '{expected}'"));
                else if (expected == "ScriptedImporter")
                {
                    var script = Path.Combine(repoRoot, Importers.ScriptedImporterScripts[Path.GetExtension(asset)]) + ".meta";
                    var scriptGuid = File.Exists(script) ? MetaFile.Parse(File.ReadAllText(script)).Guid : null;
                    if (scriptGuid == null || !File.ReadAllText(metaPath).Contains($"script: {{fileID: 11500000, guid: {scriptGuid}, type: 3}}"))
                        problems.Add(new Problem("meta", where, $"ScriptedImporter meta must name its importer script {Importers.ScriptedImporterScripts[Path.GetExtension(asset)]} (guid {scriptGuid})"));
                }
                if (!guids.TryGetValue(meta.Guid, out var users)) guids[meta.Guid] = users = new List<string>();
                users.Add(where);
            }
            foreach (var meta in AssetTree.Metas(root))
            {
                var asset = meta[..^".meta".Length];
                var name = Path.GetFileName(asset);
                if (!File.Exists(asset) && !Directory.Exists(asset))
                    problems.Add(new Problem("meta", Rel(repoRoot, meta), "orphan .meta: its asset does not exist"));
                else if (AssetTree.IsHidden(name))
                    problems.Add(new Problem("meta", Rel(repoRoot, meta), "meta of a hidden asset (Unity ignores names starting with '.' or ending with '~')"));
            }
        }
        foreach (var (guid, users) in guids.Where(g => g.Value.Count > 1))
            problems.Add(new Problem("meta", users[0], $"duplicate guid {guid} also in {string.Join(", ", users.Skip(1))}"));
        return problems;
    }

    /// <summary>Writes a canonical meta for each visible asset under the roots that lacks one; returns the paths written.</summary>
    public static List<string> WriteMissing(IEnumerable<string> roots, string projectRoot = null)
    {
        var written = new List<string>();
        foreach (var root in roots)
            foreach (var asset in AssetTree.Assets(root))
            {
                var metaPath = asset + ".meta";
                if (File.Exists(metaPath)) continue;
                bool isFolder = Directory.Exists(asset);
                string importer = Importers.For(asset, isFolder);
                string scriptGuid = null;
                if (importer == "ScriptedImporter")
                {
                    var script = Path.Combine(projectRoot ?? "", Importers.ScriptedImporterScripts[Path.GetExtension(asset)]) + ".meta";
                    if (!File.Exists(script)) throw new FileNotFoundException($"{asset} needs its importer script's meta first", script);
                    scriptGuid = MetaFile.Parse(File.ReadAllText(script)).Guid;
                }
                File.WriteAllText(metaPath, Importers.CanonicalMeta(Importers.NewGuid(), importer, isFolder, scriptGuid));
                written.Add(metaPath);
            }
        return written;
    }

    public static string Rel(string repoRoot, string path) => Path.GetRelativePath(repoRoot, path).Replace('\\', '/');
}
