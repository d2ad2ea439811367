using System.Collections.Generic;
using System.IO;
using System.Text.RegularExpressions;

namespace OpenPbd.PackageTool;

/// <summary>
/// Unity's test framework ships a custom NUnit 3.5: flags uses in Tests/ of NUnit APIs added after 3.5.
/// (A source scan; the real-Unity build also compiles the tests against Unity's own nunit.framework.dll.)
/// </summary>
public static class NUnitApiRules
{
    static readonly (Regex pattern, string api)[] Newer =
    {
        (new Regex(@"\bAssert\.Multiple\b"), "Assert.Multiple (3.6)"),
        (new Regex(@"\bAssert\.EnterMultipleScope\b"), "Assert.EnterMultipleScope (4.2)"),
        (new Regex(@"\bWarn\.(If|Unless)\b"), "Warn (3.6)"),
        (new Regex(@"\bAssert\.Warn\b"), "Assert.Warn (3.6)"),
        (new Regex(@"\bHas\.One\b"), "Has.One (3.13)"),
        (new Regex(@"\bIs\.AnyOf\b"), "Is.AnyOf (3.12)"),
        (new Regex(@"\bFixtureLifeCycle\b"), "FixtureLifeCycle (3.13)"),
        (new Regex(@"\bClassicAssert\b"), "ClassicAssert (4.0)"),
        (new Regex(@"\bAssert\.ThrowsAsync\b"), "Assert.ThrowsAsync (3.8)"),
        (new Regex(@"\bNonParallelizable\b"), "NonParallelizable (3.7)"),
        (new Regex(@"\bDefaultFloatingPointTolerance\b"), "DefaultFloatingPointTolerance (3.7)"),
        (new Regex(@"\bTestCaseSource\s*\(\s*typeof\([^)]*\)\s*,\s*nameof\([^)]*\)\s*,\s*new\s+object"), "TestCaseSource with method parameters (3.7)"),
        (new Regex(@"\bIs\.Not\.Default\b|\bIs\.Default\b"), "Is.Default (3.13)"),
        (new Regex(@"\bAssert\.That\s*\([^;]*\bIs\.EqualTo\([^;]*\)\.Within\([^;]*\)\.Ulps\b"), "Within().Ulps (3.6)"),
        (new Regex(@"\bTestContext\.AddTestAttachment\b"), "TestContext.AddTestAttachment (3.7)"),
        (new Regex(@"\bRetryAttribute\b|\[Retry\("), "Retry (3.6)"),
    };

    public static List<Problem> Check(string packageRoot)
    {
        var problems = new List<Problem>();
        var tests = Path.Combine(packageRoot, "Tests");
        if (!Directory.Exists(tests)) return problems;
        foreach (var file in Directory.EnumerateFiles(tests, "*.cs", SearchOption.AllDirectories))
        {
            var lines = File.ReadAllLines(file);
            for (int i = 0; i < lines.Length; i++)
                foreach (var (pattern, api) in Newer)
                    if (pattern.IsMatch(lines[i]))
                        problems.Add(new Problem("nunit-3.5", $"{MetaRules.Rel(packageRoot, file)}:{i + 1}", $"{api} is newer than Unity's NUnit 3.5"));
        }
        return problems;
    }
}
