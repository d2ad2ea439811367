using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using NUnit.Framework;
using OpenPbd.Cli;
using OpenPbd.IO;

namespace OpenPbd.Cli.Tests;

[NonParallelizable]
public class ProgressTests
{
    [Test]
    public void ATerminalSeesTheLineRewrittenInPlaceAndErasedAtTheEnd()
    {
        var writer = new StringWriter();
        using (var progress = new Progress(writer, true, TimeSpan.Zero))
        {
            progress.Bytes("loading x")(50_000_000, 100_000_000);
            progress.Bytes("loading x")(100_000_000, 100_000_000);
        }
        string text = writer.ToString();
        StringAssert.Contains("\rloading x 50 / 100 MB (50%)", text);
        StringAssert.Contains("\rloading x 100 / 100 MB (100%)", text);
        Assert.That(text, Does.EndWith("\r" + new string(' ', "loading x 100 / 100 MB (100%)".Length) + "\r"), "erased");
    }

    [Test]
    public void ALogOrPipeSeesNothing()
    {
        var writer = new StringWriter();
        using (var progress = new Progress(writer, false, TimeSpan.Zero)) progress.Report(() => "frame 1/2");
        Assert.That(writer.ToString(), Is.Empty);
    }

    [Test]
    public void SimulateWritesNoProgressWhenStderrIsRedirected()
    {
        // dotnet test redirects stderr, as a CI log does.
        Assume.That(Console.IsErrorRedirected, Is.True);
        var (code, _, errors) = Cli.Run("simulate", "--frames", "120");
        Assert.That(code, Is.EqualTo(0), errors);
        Assert.That(errors, Does.Not.Contain("\r"));
    }

    [Test]
    public void AJBeamFolderReportsProgressPerFile()
    {
        string dir = Path.Combine(Path.GetTempPath(), "openpbd-progress-" + Guid.NewGuid().ToString("N"));
        Directory.CreateDirectory(dir);
        try
        {
            string Part(string name, string slotType) =>
                $"{{\"{name}\": {{\"slotType\": \"{slotType}\", \"nodes\": [[\"id\", \"posX\", \"posY\", \"posZ\"], [\"{name}0\", 0, 0, 0], [\"{name}1\", 1, 0, 0]], " +
                $"\"beams\": [[\"id1:\", \"id2:\"], [\"{name}0\", \"{name}1\"]]}}}}";
            File.WriteAllText(Path.Combine(dir, "a.jbeam"), Part("car", "main"));
            File.WriteAllText(Path.Combine(dir, "b.jbeam"), Part("spare", "spare") + new string(' ', 1000));
            long a = new FileInfo(Path.Combine(dir, "a.jbeam")).Length, b = new FileInfo(Path.Combine(dir, "b.jbeam")).Length;
            var calls = new List<(long, long)>();
            var writer = new StringWriter();
            using (var progress = new Progress(writer, true, TimeSpan.Zero))
            {
                var line = progress.Bytes("loading " + dir);
                var read = BodyReader.ReadPath(dir, null, (done, total) => { calls.Add((done, total)); line(done, total); });
                Assert.That(read.Succeeded, Is.True, string.Join("\n", read.Errors));
            }
            Assert.That(calls, Is.EqualTo(new[] { (a, a + b), (a + b, a + b) }), "one call per file, in the order they are parsed");
            StringAssert.Contains($"\rloading {dir} 0 / 0 MB ({100.0 * a / (a + b):F0}%)", writer.ToString());
            StringAssert.Contains($"\rloading {dir} 0 / 0 MB (100%)", writer.ToString());
        }
        finally { Directory.Delete(dir, true); }
    }
}
