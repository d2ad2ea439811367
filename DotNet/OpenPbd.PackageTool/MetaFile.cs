using System.Text.RegularExpressions;

namespace OpenPbd.PackageTool;

/// <summary>The parts of a .meta the rules look at.</summary>
public sealed record MetaFile(int? FileFormatVersion, string Guid, bool FolderAsset, string Importer)
{
    static readonly Regex GuidLine = new(@"^guid: (\S*)\s*$", RegexOptions.Multiline);
    static readonly Regex VersionLine = new(@"\AfileFormatVersion: (\d+)\s*$", RegexOptions.Multiline);
    static readonly Regex TopKey = new(@"^([A-Za-z]+):\s*$", RegexOptions.Multiline);

    public static MetaFile Parse(string text)
    {
        text = text.TrimStart('\uFEFF').Replace("\r\n", "\n");
        var version = VersionLine.Match(text);
        var guid = GuidLine.Match(text);
        var importer = TopKey.Match(text);
        return new MetaFile(
            version.Success ? int.Parse(version.Groups[1].Value) : null,
            guid.Success ? guid.Groups[1].Value : null,
            Regex.IsMatch(text, @"^folderAsset: yes\s*$", RegexOptions.Multiline),
            importer.Success ? importer.Groups[1].Value : null);
    }

    public static bool IsWellFormedGuid(string guid) => guid != null && Regex.IsMatch(guid, "^[0-9a-f]{32}$");

    /// <summary>
    /// A GUID a person typed rather than one drawn at random: fewer than 8 distinct digits, a run such as
    /// 0123456 or abcdef, or not uuid4 (version nibble 4, variant 8-b) as this project's tool writes them.
    /// </summary>
    public static bool IsLowEntropy(string guid)
    {
        if (!IsWellFormedGuid(guid)) return true;
        var distinct = new System.Collections.Generic.HashSet<char>(guid).Count;
        if (distinct < 8) return true;
        foreach (var run in new[] { "0123456", "123456", "abcdef", "a1b2c3", "0000000", "fedcba", "654321" })
            if (guid.Contains(run)) return true;
        return guid[12] != '4' || "89ab".IndexOf(guid[16]) < 0;
    }
}
