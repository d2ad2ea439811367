namespace OpenPbd.PackageTool;

/// <summary>One broken package rule: where, and what is wrong.</summary>
public sealed record Problem(string Rule, string Path, string Message)
{
    public override string ToString() => $"{Rule}: {Path}: {Message}";
}
