using System.Collections.Generic;
using System.IO;
using System.Linq;

namespace OpenPbd.PackageTool;

/// <summary>The assets Unity's AssetDatabase sees under a root: it skips names starting with '.' or ending with '~'.</summary>
public static class AssetTree
{
    public static bool IsHidden(string name) => name.StartsWith('.') || name.EndsWith('~');

    /// <summary>Every visible file and folder under <paramref name="root"/> except .meta files (the root itself excluded).</summary>
    public static IEnumerable<string> Assets(string root)
    {
        foreach (var entry in Directory.EnumerateFileSystemEntries(root).OrderBy(p => p, System.StringComparer.Ordinal))
        {
            var name = Path.GetFileName(entry);
            if (IsHidden(name) || name.EndsWith(".meta")) continue;
            yield return entry;
            if (Directory.Exists(entry))
                foreach (var child in Assets(entry)) yield return child;
        }
    }

    /// <summary>Every .meta under the visible part of <paramref name="root"/>.</summary>
    public static IEnumerable<string> Metas(string root)
    {
        foreach (var file in Directory.EnumerateFiles(root, "*.meta")) yield return file;
        foreach (var dir in Directory.EnumerateDirectories(root))
            if (!IsHidden(Path.GetFileName(dir)))
                foreach (var meta in Metas(dir)) yield return meta;
    }
}
