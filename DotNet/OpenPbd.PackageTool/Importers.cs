using System;
using System.Collections.Generic;
using System.IO;

namespace OpenPbd.PackageTool;

/// <summary>The importer Unity 2022.3 writes into a new .meta for each kind of asset, and its canonical block.</summary>
public static class Importers
{
    static readonly Dictionary<string, string> ByExtension = new(StringComparer.OrdinalIgnoreCase)
    {
        [".cs"] = "MonoImporter",
        [".asmdef"] = "AssemblyDefinitionImporter",
        [".asmref"] = "AssemblyDefinitionReferenceImporter",
        [".json"] = "TextScriptImporter", [".txt"] = "TextScriptImporter", [".md"] = "TextScriptImporter",
        [".bytes"] = "TextScriptImporter", [".xml"] = "TextScriptImporter", [".csv"] = "TextScriptImporter",
        [".yaml"] = "TextScriptImporter", [".yml"] = "TextScriptImporter", [".html"] = "TextScriptImporter",
        [".htm"] = "TextScriptImporter", [".fnt"] = "TextScriptImporter",
        [".prefab"] = "PrefabImporter",
        [".asset"] = "NativeFormatImporter", [".mat"] = "NativeFormatImporter", [".physicMaterial"] = "NativeFormatImporter",
        [".dll"] = "PluginImporter",
        [".shader"] = "ShaderImporter",
        [".png"] = "TextureImporter", [".jpg"] = "TextureImporter", [".tga"] = "TextureImporter",
        [".fbx"] = "ModelImporter", [".obj"] = "ModelImporter",
    };

    /// <summary>Extensions the package imports with its own ScriptedImporter, and that importer's script (from the project root).</summary>
    public static readonly Dictionary<string, string> ScriptedImporterScripts = new(StringComparer.OrdinalIgnoreCase)
    {
        [".jbeam"] = "Packages/com.openpbd.softbody/Editor/JBeam/JBeamImporter.cs",
    };

    /// <summary>The importer block a fresh meta of <paramref name="path"/> carries.</summary>
    public static string For(string path, bool isFolder)
    {
        if (isFolder) return "DefaultImporter";
        if (ScriptedImporterScripts.ContainsKey(Path.GetExtension(path))) return "ScriptedImporter";
        if (Path.GetFileName(path) == "package.json") return "PackageManifestImporter";
        return ByExtension.TryGetValue(Path.GetExtension(path), out var importer) ? importer : "DefaultImporter";
    }

    /// <summary>Canonical meta text for the importers this tool writes (those of text, code, folders and unknown files).</summary>
    public static string CanonicalMeta(string guid, string importer, bool isFolder, string scriptGuid = null)
    {
        var head = $"fileFormatVersion: 2\nguid: {guid}\n" + (isFolder ? "folderAsset: yes\n" : "");
        const string tail = "  userData: \n  assetBundleName: \n  assetBundleVariant: \n";
        return importer switch
        {
            "MonoImporter" => head + "MonoImporter:\n  externalObjects: {}\n  serializedVersion: 2\n  defaultReferences: []\n  executionOrder: 0\n  icon: {instanceID: 0}\n" + tail,
            "ScriptedImporter" when scriptGuid != null => head + "ScriptedImporter:\n  internalIDToNameTable: []\n  externalObjects: {}\n  serializedVersion: 2\n"
                + tail + $"  script: {{fileID: 11500000, guid: {scriptGuid}, type: 3}}\n",
            "DefaultImporter" or "TextScriptImporter" or "AssemblyDefinitionImporter" or "AssemblyDefinitionReferenceImporter" or "PackageManifestImporter"
                => head + importer + ":\n  externalObjects: {}\n" + tail,
            _ => throw new NotSupportedException($"no canonical template for {importer}: let Unity write this meta"),
        };
    }

    /// <summary>A random GUID in Unity's 32-lowercase-hex form (uuid4).</summary>
    public static string NewGuid() => Guid.NewGuid().ToString("N");
}
