using System;
using System.IO;
using System.Linq;
using System.Text.Json;
using NUnit.Framework;
using OpenPbd.Cli;

namespace OpenPbd.Cli.Tests;

[NonParallelizable]
public class SimulateCommandTests
{
    static string Sample(string name)
    {
        for (var d = new DirectoryInfo(TestContext.CurrentContext.TestDirectory); d != null; d = d.Parent)
        {
            var path = Path.Combine(d.FullName, "Assets", "Resources", "OpenPbd", name);
            if (File.Exists(path)) return path;
        }
        throw new FileNotFoundException(name);
    }

    static (int code, string output) Run(params string[] args)
    {
        var (code, output, _) = Cli.Run(args);
        return (code, output);
    }

    [Test]
    public void ReportHoldsSettingsAndEveryKthFrame()
    {
        var report = Path.Combine(Path.GetTempPath(), $"openpbd-report-{Guid.NewGuid():N}.json");
        try
        {
            var (code, output) = Run("simulate", Sample("chain.json"), "--frames", "20", "--every", "5", "--report", report);
            Assert.That(code, Is.EqualTo(0), output);
            Assert.That(output, Does.Contain("particles   20"));
            Assert.That(output, Does.Contain("ns per constraint projection"));
            using var doc = JsonDocument.Parse(File.ReadAllText(report));
            var root = doc.RootElement;
            Assert.That(root.GetProperty("settings").GetProperty("substeps").GetInt32(), Is.EqualTo(10));
            var frames = root.GetProperty("frames").EnumerateArray().ToArray();
            Assert.That(frames.Select(f => f.GetProperty("frame").GetInt32()), Is.EqualTo(new[] { 0, 5, 10, 15, 20 }));
            var last = frames[^1];
            Assert.That(last.GetProperty("time").GetDouble(), Is.EqualTo(20.0 / 60.0).Within(1e-5));
            var particles = last.GetProperty("particles").EnumerateArray().ToArray();
            Assert.That(particles.Length, Is.EqualTo(20));
            Assert.That(particles[0].GetProperty("id").GetString(), Is.EqualTo("p0"));
            Assert.That(particles[0].GetProperty("position").GetArrayLength(), Is.EqualTo(3));
            foreach (var key in new[] { "kinetic", "gravitational", "elastic", "maxStrain" })
                Assert.That(double.IsFinite(last.GetProperty(key).GetDouble()), Is.True, key);
        }
        finally { File.Delete(report); }
    }

    static double Summary(string output, string line, string after)
    {
        var text = output.Split('\n').First(l => l.StartsWith(line));
        var word = text.Substring(text.IndexOf(after, StringComparison.Ordinal) + after.Length).Trim().Split(' ', ',')[0];
        return double.Parse(word, System.Globalization.CultureInfo.InvariantCulture);
    }

    [TestCase("--dt", "10", "--substeps", "1")]
    [TestCase("--dt", "0.001", "--substeps", "1")]
    [TestCase("--dt", "0.25", "--substeps", "50")]
    public void StartingEnergyOfTheRestingClotheslineDoesNotDependOnTheStep(string o1, string v1, string o2, string v2)
    {
        // Issue 12: 24 J by default, 1780 J with --dt 10 --substeps 1 (the Verlet velocity -g h / 2 counted as motion).
        var (code, standard) = Run("simulate", Sample("clothesline.json"), "--frames", "1");
        Assert.That(code, Is.EqualTo(0), standard);
        var (code2, other) = Run("simulate", Sample("clothesline.json"), "--frames", "1", o1, v1, o2, v2);
        Assert.That(code2, Is.EqualTo(0), other);
        double start = Summary(standard, "energy", "start");
        Assert.That(Summary(other, "energy", "start"), Is.EqualTo(start).Within(1e-6 * Math.Abs(start)));
    }

    [Test]
    public void FrameZeroOfTheReportHoldsTheConfiguredVelocities()
    {
        var report = Path.Combine(Path.GetTempPath(), $"openpbd-report-{Guid.NewGuid():N}.json");
        try
        {
            var (code, output) = Run("simulate", Sample("clothesline.json"), "--frames", "2", "--every", "1", "--report", report);
            Assert.That(code, Is.EqualTo(0), output);
            using var doc = JsonDocument.Parse(File.ReadAllText(report));
            var frames = doc.RootElement.GetProperty("frames").EnumerateArray().ToArray();
            Assert.That(frames[0].GetProperty("velocityTime").GetDouble(), Is.EqualTo(0.0));
            Assert.That(frames[0].GetProperty("kinetic").GetDouble(), Is.EqualTo(0.0), "the clothesline starts at rest");
            foreach (var p in frames[0].GetProperty("particles").EnumerateArray())
                foreach (var c in p.GetProperty("velocity").EnumerateArray())
                    Assert.That(c.GetDouble(), Is.EqualTo(0.0), p.GetProperty("id").GetString());
            var h = 1.0 / 60.0 / doc.RootElement.GetProperty("settings").GetProperty("substeps").GetInt32();
            Assert.That(frames[1].GetProperty("velocityTime").GetDouble(), Is.EqualTo(frames[1].GetProperty("time").GetDouble() - h / 2).Within(1e-9),
                "the Verlet velocity is the mean over the last substep");
        }
        finally { File.Delete(report); }
    }

    [Test]
    public void MaxStrainIsTakenOverEveryFrameWhateverTheReport()
    {
        // The chain falls from rest and swings: its strain peaks early, between the frames a sparse report holds.
        var report = Path.Combine(Path.GetTempPath(), $"openpbd-report-{Guid.NewGuid():N}.json");
        try
        {
            var (_, dense) = Run("simulate", Sample("chain.json"), "--frames", "60", "--every", "1", "--report", report);
            using (var doc = JsonDocument.Parse(File.ReadAllText(report)))
            {
                double peak = doc.RootElement.GetProperty("frames").EnumerateArray().Max(f => f.GetProperty("maxStrain").GetDouble());
                Assert.That(Summary(dense, "max strain", "max strain"), Is.EqualTo(peak).Within(1e-3 * peak), "the peak of the reported frames");
                Assert.That(peak, Is.GreaterThan(0.0));
            }
            var (_, sparse) = Run("simulate", Sample("chain.json"), "--frames", "60", "--every", "59", "--report", report);
            var (_, none) = Run("simulate", Sample("chain.json"), "--frames", "60");
            Assert.That(Summary(sparse, "max strain", "max strain"), Is.EqualTo(Summary(dense, "max strain", "max strain")));
            Assert.That(Summary(none, "max strain", "max strain"), Is.EqualTo(Summary(dense, "max strain", "max strain")));
        }
        finally { File.Delete(report); }
    }

    [Test]
    public void ParticlesReachingMaxSpeedAreWarnedWithTheFrameAndASlowRunIsNot()
    {
        // A free particle with maxSpeed 1 m/s: Verlet's staggered speed after n substeps of h = 1/600 s is g h (n - 1/2),
        // which passes 1 m/s at substep 62 (t = 0.103 s), in frame 7 of 1/60 s.
        var capped = Path.Combine(Path.GetTempPath(), $"openpbd-capped-{Guid.NewGuid():N}.json");
        File.WriteAllText(capped, "{ \"format\": \"openpbd-softbody\", \"version\": 1, \"solver\": { \"maxSpeed\": 1 }, " +
                                  "\"particles\": [ { \"id\": \"a\", \"position\": [0, 10, 0] } ] }");
        try
        {
            var (code, _, errors) = Cli.Run("simulate", capped, "--frames", "30");
            Assert.That(code, Is.EqualTo(0), errors);
            StringAssert.Contains("warning: particles reached maxSpeed (1 m/s) at frame 7,", errors);
            var (slowCode, _, slowErrors) = Cli.Run("simulate", capped, "--frames", "6");
            Assert.That(slowCode, Is.EqualTo(0));
            Assert.That(slowErrors, Does.Not.Contain("maxSpeed"), "60 substeps of fall: 0.973 m/s");
        }
        finally { File.Delete(capped); }
    }

    [Test]
    public void BrokenFileExitsWithOneAndBadOptionsWithTwo()
    {
        var broken = Path.Combine(Path.GetTempPath(), $"openpbd-broken-{Guid.NewGuid():N}.json");
        File.WriteAllText(broken, "{ \"format\": \"openpbd-softbody\", \"version\": 1, \"particles\": [ { \"id\": \"a\" } ] }");
        try
        {
            Assert.That(Run("simulate", broken).code, Is.EqualTo(1));
            Assert.That(Run("simulate", Sample("chain.json"), "--frames", "0").code, Is.EqualTo(2));
            Assert.That(Run("simulate", Sample("chain.json"), "--dt", "-1").code, Is.EqualTo(2));
            Assert.That(Run("simulate", Sample("chain.json"), "--bogus", "1").code, Is.EqualTo(2));
            Assert.That(Run("frobnicate").code, Is.EqualTo(2));
        }
        finally { File.Delete(broken); }
    }

    [Test]
    public void OverridesReachTheSolver()
    {
        var (code, output) = Run("simulate", Sample("chain.json"), "--frames", "3", "--substeps", "3", "--iterations", "2", "--mode", "colored");
        Assert.That(code, Is.EqualTo(0));
        Assert.That(output, Does.Contain("3 substeps x 2 iterations, Colored"));
    }
}

[NonParallelizable]
public class InspectCommandTests
{
    static string Corpus(string name)
    {
        for (var d = new DirectoryInfo(TestContext.CurrentContext.TestDirectory); d != null; d = d.Parent)
        {
            var path = Path.Combine(d.FullName, "shared", "jbeam-corpus", name);
            if (File.Exists(path)) return path;
        }
        if (Environment.GetEnvironmentVariable("OPENPBD_REQUIRE_CORPUS") == "1")
            Assert.Fail("the shared jbeam-corpus folder is not beside this checkout, and OPENPBD_REQUIRE_CORPUS=1 requires it");
        Assert.Ignore("the shared jbeam-corpus folder is not beside this checkout");
        return null;
    }

    static (int code, string output) Run(params string[] args)
    {
        var (code, output, _) = Cli.Run(args);
        return (code, output);
    }

    [Test]
    public void JsonInspectionCountsAJBeamBody()
    {
        var (code, output) = Run("inspect", Corpus("ntoff__beamng-mods__hoist_parts.jbeam"), "--json");
        Assert.That(code, Is.EqualTo(0));
        using var doc = JsonDocument.Parse(output);
        var root = doc.RootElement;
        Assert.That(root.GetProperty("nodes").GetInt32(), Is.EqualTo(12), "nodes(12) in the manifest");
        Assert.That(root.GetProperty("beams").GetInt32(), Is.EqualTo(40), "beams(40)");
        Assert.That(root.GetProperty("errors").GetArrayLength(), Is.EqualTo(0));
        Assert.That(root.GetProperty("mass").GetDouble(), Is.GreaterThan(0));
    }

    [Test]
    public void BrokenJBeamExitsWithOneAndListsTheErrorLine()
    {
        var (code, output) = Run("inspect", Corpus("webdevred__jbeam_edit__invalid_fender.jbeam"));
        Assert.That(code, Is.EqualTo(1));
        Assert.That(output, Does.Contain("invalid_fender.jbeam(10,7): expected key"));
    }
}
