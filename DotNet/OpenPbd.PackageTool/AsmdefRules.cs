using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Text.Json;

namespace OpenPbd.PackageTool;

/// <summary>
/// Assembly definition rules: unique names; references resolve to an asmdef of the package or to an assembly of a
/// declared dependency; precompiled references come from declared dependencies; Editor asmdefs are Editor-only;
/// test asmdefs (under Tests/) override references with nunit.framework.dll, reference the TestRunner, are constrained
/// to UNITY_INCLUDE_TESTS and not auto-referenced; and every .cs lies under an asmdef or asmref.
/// </summary>
public static class AsmdefRules
{
    /// <summary>The assemblies each dependency package provides (asmdef names, or precompiled DLL file names).</summary>
    public static readonly Dictionary<string, string[]> AssembliesOfPackage = new()
    {
        ["com.unity.burst"] = new[] { "Unity.Burst" },
        ["com.unity.collections"] = new[] { "Unity.Collections" },
        ["com.unity.mathematics"] = new[] { "Unity.Mathematics" },
        ["com.unity.test-framework"] = new[] { "UnityEngine.TestRunner", "UnityEditor.TestRunner", "nunit.framework.dll" },
        ["com.unity.nuget.newtonsoft-json"] = new[] { "Newtonsoft.Json.dll" },
    };

    public static List<Problem> Check(string packageRoot)
    {
        var problems = new List<Problem>();
        var declared = new HashSet<string>();
        var pjPath = Path.Combine(packageRoot, "package.json");
        if (File.Exists(pjPath) && JsonDocument.Parse(File.ReadAllText(pjPath)).RootElement.TryGetProperty("dependencies", out var deps))
            foreach (var d in deps.EnumerateObject())
                if (AssembliesOfPackage.TryGetValue(d.Name, out var provided)) declared.UnionWith(provided);

        var asmdefs = AssetTree.Assets(packageRoot).Where(p => p.EndsWith(".asmdef")).ToList();
        var byName = new Dictionary<string, string>();
        var editorOnlyByName = new Dictionary<string, bool>();
        var parsed = new List<(string path, JsonElement json)>();
        foreach (var path in asmdefs)
        {
            var rel = MetaRules.Rel(packageRoot, path);
            JsonElement a;
            try { a = JsonDocument.Parse(File.ReadAllText(path)).RootElement; }
            catch (JsonException e) { problems.Add(new Problem("asmdef", rel, "not valid JSON: " + e.Message)); continue; }
            var name = a.TryGetProperty("name", out var n) ? n.GetString() : null;
            if (string.IsNullOrEmpty(name)) { problems.Add(new Problem("asmdef", rel, "has no name")); continue; }
            if (byName.TryGetValue(name, out var other)) problems.Add(new Problem("asmdef", rel, $"name {name} is also used by {other}"));
            else byName[name] = rel;
            editorOnlyByName[name] = a.TryGetProperty("includePlatforms", out var inc) && inc.ValueKind == JsonValueKind.Array
                                     && inc.GetArrayLength() == 1 && inc[0].GetString() == "Editor";
            parsed.Add((path, a));
        }

        foreach (var (path, a) in parsed)
        {
            var rel = MetaRules.Rel(packageRoot, path);
            void Fail(string m) => problems.Add(new Problem("asmdef", rel, m));
            string[] List(string key) => a.TryGetProperty(key, out var v) && v.ValueKind == JsonValueKind.Array
                ? v.EnumerateArray().Select(x => x.GetString()).ToArray() : System.Array.Empty<string>();
            bool Bool(string key) => a.TryGetProperty(key, out var v) && v.ValueKind == JsonValueKind.True;
            bool BoolOr(string key, bool fallback) => a.TryGetProperty(key, out var v) ? v.ValueKind == JsonValueKind.True : fallback;

            var references = List("references");
            var precompiled = List("precompiledReferences");
            var include = List("includePlatforms");
            var exclude = List("excludePlatforms");
            var defines = List("defineConstraints");
            foreach (var r in references)
                if (r.StartsWith("GUID:")) Fail($"reference {r} by GUID: reference by name so the rules can follow it");
                else if (!byName.ContainsKey(r) && !declared.Contains(r)) Fail($"reference '{r}' is neither a package asmdef nor an assembly of a declared dependency");
            foreach (var p in precompiled)
                if (!declared.Contains(p)) Fail($"precompiled reference '{p}' comes from no declared dependency");
            if (precompiled.Length > 0 && !Bool("overrideReferences")) Fail("precompiledReferences are ignored unless overrideReferences is true");
            if (include.Length > 0 && exclude.Length > 0) Fail("includePlatforms and excludePlatforms are both set");

            var dir = MetaRules.Rel(packageRoot, Path.GetDirectoryName(path));
            bool editorOnly = include.Length == 1 && include[0] == "Editor";
            if ((dir == "Editor" || dir.StartsWith("Editor/") || dir == "Tests/Editor") && !editorOnly)
                Fail("an Editor assembly must have includePlatforms [\"Editor\"]");
            if (!editorOnly && references.Any(r => editorOnlyByName.TryGetValue(r, out var target) && target))
                Fail("a runtime assembly references an Editor-only assembly");
            if (dir.StartsWith("Tests"))
            {
                if (!Bool("overrideReferences")) Fail("test asmdef needs overrideReferences true");
                if (!precompiled.Contains("nunit.framework.dll")) Fail("test asmdef needs precompiledReferences nunit.framework.dll");
                if (!references.Contains("UnityEngine.TestRunner")) Fail("test asmdef must reference UnityEngine.TestRunner");
                if (editorOnly && !references.Contains("UnityEditor.TestRunner")) Fail("Editor test asmdef must reference UnityEditor.TestRunner");
                if (!defines.Contains("UNITY_INCLUDE_TESTS")) Fail("test asmdef needs defineConstraints UNITY_INCLUDE_TESTS");
                if (BoolOr("autoReferenced", true)) Fail("test asmdef must set autoReferenced false");
            }
            else if (precompiled.Contains("nunit.framework.dll") || references.Contains("UnityEngine.TestRunner"))
                Fail("only asmdefs under Tests/ may reference NUnit or the TestRunner");
        }

        var owners = new HashSet<string>(asmdefs.Select(Path.GetDirectoryName));
        owners.UnionWith(AssetTree.Assets(packageRoot).Where(p => p.EndsWith(".asmref")).Select(Path.GetDirectoryName));
        foreach (var cs in AssetTree.Assets(packageRoot).Where(p => p.EndsWith(".cs")))
        {
            var d = Path.GetDirectoryName(cs);
            while (d != null && !owners.Contains(d) && d.Length > packageRoot.TrimEnd('/').Length) d = Path.GetDirectoryName(d);
            if (d == null || !owners.Contains(d)) problems.Add(new Problem("asmdef", MetaRules.Rel(packageRoot, cs), ".cs file is under no asmdef or asmref"));
        }
        return problems;
    }
}
