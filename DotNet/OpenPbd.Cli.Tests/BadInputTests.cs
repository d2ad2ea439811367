using System;
using System.IO;
using System.Linq;
using NUnit.Framework;
using OpenPbd.Cli;

namespace OpenPbd.Cli.Tests;

/// <summary>Input the CLI cannot simulate is refused with a message naming the value, never a crash or NaN output.</summary>
[NonParallelizable]
public class BadInputTests
{
    static (int code, string output, string errors) Run(params string[] args) => Cli.Run(args);

    static string Json(string particles, string sticks = "") =>
        "{ \"format\": \"openpbd-softbody\", \"version\": 1, \"particles\": [" + particles + "], \"sticks\": [" + sticks + "] }";

    static string Write(string text)
    {
        string path = Path.Combine(Path.GetTempPath(), $"openpbd-bad-{Guid.NewGuid():N}.json");
        File.WriteAllText(path, text);
        return path;
    }

    static readonly string Pair = Json("{\"id\": \"a\", \"position\": [0, 1, 0], \"fixed\": true}, {\"id\": \"b\", \"position\": [0, 0, 0]}", "{\"a\": \"a\", \"b\": \"b\"}");

    [TestCase("--substeps", "100000")]
    [TestCase("--iterations", "100000")]
    [TestCase("--dt", "1e-45")]
    [TestCase("--dt", "NaN")]
    public void OptionsBeyondTheDocumentedLimitsAreRefused(string option, string value)
    {
        string file = Write(Pair);
        try
        {
            var (code, output, errors) = Run("simulate", file, option, value, "--frames", "2");
            Assert.That(code, Is.Not.EqualTo(0));
            StringAssert.Contains(option, errors + output);
            StringAssert.Contains(value, errors + output);
        }
        finally { File.Delete(file); }
    }

    [Test]
    public void AClampedFrameIsWarnedAndTheSimulatedTimeReported()
    {
        string file = Write(Pair);
        try
        {
            var (code, output, errors) = Run("simulate", file, "--dt", "10", "--frames", "4");
            Assert.That(code, Is.EqualTo(0), errors);
            StringAssert.Contains("clamped to the solver's longest frame (maxFrameDt) of 0.25 s", errors);
            StringAssert.Contains("simulated 1 s", output, "4 frames of 0.25 s");
        }
        finally { File.Delete(file); }
    }

    [TestCase("position", "[3e38, 0, 0]")]
    [TestCase("velocity", "[1e30, 0, 0]")]
    public void HugeFiniteValuesAreALocatedErrorAtTheReader(string key, string value)
    {
        string extra = key == "position" ? "\"position\": " + value : "\"position\": [0, 0, 0], \"velocity\": " + value;
        string file = Write(Json("{\"id\": \"p\", " + extra + "}"));
        try
        {
            var (code, _, errors) = Run("simulate", file, "--frames", "2");
            Assert.That(code, Is.EqualTo(1));
            StringAssert.Contains($"{key}[0] must be within", errors);
            StringAssert.Contains("(1,", errors, "with its line and column");
        }
        finally { File.Delete(file); }
    }

    [Test]
    public void AReportIntoAFolderOrAMissingFolderIsRefusedBeforeSimulating()
    {
        string file = Write(Pair);
        try
        {
            var (code, _, errors) = Run("simulate", file, "--report", Path.GetTempPath());
            Assert.That(code, Is.Not.EqualTo(0));
            StringAssert.Contains("is a folder", errors);
            (code, _, errors) = Run("simulate", file, "--report", Path.Combine(Path.GetTempPath(), $"missing-{Guid.NewGuid():N}", "r.json"));
            Assert.That(code, Is.Not.EqualTo(0));
            StringAssert.Contains("does not exist", errors);
        }
        finally { File.Delete(file); }
    }

    [Test]
    public void ABodyWithoutConstraintsPrintsNoProjectionCost()
    {
        string file = Write(Json("{\"id\": \"p\", \"position\": [0, 0, 0]}"));
        try
        {
            var (code, output, errors) = Run("simulate", file, "--frames", "3");
            Assert.That(code, Is.EqualTo(0), errors);
            StringAssert.Contains("no sticks or pins", output);
            StringAssert.DoesNotContain("ns per constraint projection", output);
        }
        finally { File.Delete(file); }
    }

    [TestCase("inspect")]
    [TestCase("simulate")]
    public void AnEmptyPathIsAUsageErrorNotACrash(string command)
    {
        var (code, output, errors) = Run(command, "");
        Assert.That(code, Is.EqualTo(2), output + errors);
        StringAssert.Contains("the file path is empty", errors);
        var (configCode, _, configErrors) = Run("inspect", "x.jbeam", "--config", "");
        Assert.That(configCode, Is.EqualTo(2));
        StringAssert.Contains("--config needs a .pc file path", configErrors);
    }

    [Test]
    public void AFlagGivenTwiceIsAsGivenOnceAsARepeatedOptionKeepsItsLastValue()
    {
        string file = Write(Pair);
        try
        {
            var (onceCode, once, onceErrors) = Run("inspect", file, "--json");
            Assert.That(onceCode, Is.EqualTo(0), onceErrors);
            var (code, output, errors) = Run("inspect", file, "--json", "--json");
            Assert.That(code, Is.EqualTo(0), errors);
            Assert.That(output, Is.EqualTo(once));
            var (unknownCode, _, unknownErrors) = Run("inspect", file, "--jsn");
            Assert.That(unknownCode, Is.EqualTo(2));
            StringAssert.Contains("unknown option --jsn", unknownErrors);
        }
        finally { File.Delete(file); }
    }

    [Test]
    public void TheSolverSectionOfAFileIsHeldToTheLimitsToo()
    {
        string file = Write(Pair.Replace("\"version\": 1,", "\"version\": 1, \"solver\": {\"substeps\": 100000000},"));
        try
        {
            var (code, output, errors) = Run("simulate", file, "--frames", "2");
            Assert.That(code, Is.EqualTo(1), "refused at the reader, not a run that looks like a hang");
            StringAssert.Contains("substeps must be at most 1000", errors);
        }
        finally { File.Delete(file); }
    }

    [Test]
    public void OptionsThatTogetherExceedTheLimitsAreRefused()
    {
        // --dt 0.25 with the file's maxSubstepDt of 1e-4 would need 2500 substeps a frame.
        string file = Write(Pair.Replace("\"version\": 1,", "\"version\": 1, \"solver\": {\"maxSubstepDt\": 0.0001},"));
        try
        {
            var (code, _, errors) = Run("simulate", file, "--dt", "0.25", "--frames", "2");
            Assert.That(code, Is.EqualTo(2));
            StringAssert.Contains("maxSubstepDt", errors);
        }
        finally { File.Delete(file); }
    }

    [Test]
    public void ARelativeDriftIsNotShownWhenTheStartEnergyIsZero()
    {
        // Two free particles at y = 0, at rest: start energy 0 J; they fall.
        string file = Write(Json("{\"id\": \"a\", \"position\": [0, 0, 0]}, {\"id\": \"b\", \"position\": [1, 0, 0]}"));
        try
        {
            var (code, output, errors) = Run("simulate", file, "--frames", "30");
            Assert.That(code, Is.EqualTo(0), errors);
            StringAssert.Contains("start 0 J", output);
            StringAssert.Contains("no relative drift: the start energy is 0", output);
            StringAssert.DoesNotContain("%", output.Split('\n').First(l => l.StartsWith("energy")));
        }
        finally { File.Delete(file); }
    }
}
