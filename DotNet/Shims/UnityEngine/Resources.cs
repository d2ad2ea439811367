using System;
using System.Collections.Generic;
using System.IO;

namespace UnityEngine
{
    /// <summary>
    /// Shim of UnityEngine.Resources. Load(path) finds "path.ext" (no extension in the path, as in Unity) under the
    /// registered Resources folders: text extensions load as TextAsset, and other files load through the importer registered
    /// for their extension (the Editor shim registers [ScriptedImporter]s), as Unity loads imported assets.
    /// </summary>
    public static class Resources
    {
        static readonly HashSet<string> s_TextExtensions = new HashSet<string>(StringComparer.OrdinalIgnoreCase)
            { ".txt", ".json", ".bytes", ".xml", ".csv", ".yaml", ".yml", ".html", ".htm", ".fnt", ".md" };

        public static T Load<T>(string path) where T : Object => Load(path, typeof(T)) as T;

        public static Object Load(string path) => Load(path, typeof(Object));

        public static Object Load(string path, Type systemTypeInstance)
        {
            foreach (var root in Harness.ResourceFolders.Roots)
            {
                var folder = Path.Combine(root, Path.GetDirectoryName(path) ?? "");
                if (!Directory.Exists(folder)) continue;
                var name = Path.GetFileName(path);
                foreach (var file in Directory.GetFiles(folder, name + ".*"))
                {
                    var ext = Path.GetExtension(file);
                    if (ext == ".meta" || Path.GetFileNameWithoutExtension(file) != name) continue;
                    Object asset = null;
                    if (s_TextExtensions.Contains(ext)) asset = new TextAsset(File.ReadAllText(file)) { name = name };
                    else if (Harness.ResourceFolders.Importers.TryGetValue(ext.TrimStart('.').ToLowerInvariant(), out var import)) asset = import(file);
                    if (asset != null && systemTypeInstance.IsInstanceOfType(asset)) return asset;
                }
            }
            return null;
        }
    }
}

namespace UnityEngine.Harness
{
    /// <summary>Harness-only (not Unity API): where the Resources shim looks, and how it imports non-text files.</summary>
    public static class ResourceFolders
    {
        /// <summary>Folders named Resources (as Unity collects them from Assets and packages).</summary>
        public static readonly List<string> Roots = new List<string>();

        /// <summary>Extension (without dot, lower case) to an import function returning the main object.</summary>
        public static readonly Dictionary<string, Func<string, Object>> Importers = new Dictionary<string, Func<string, Object>>();
    }
}
