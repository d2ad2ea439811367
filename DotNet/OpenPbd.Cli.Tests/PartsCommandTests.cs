using System;
using System.IO;
using System.Linq;
using System.Text;
using System.Text.Json;
using System.Text.RegularExpressions;
using NUnit.Framework;
using OpenPbd.Cli;

namespace OpenPbd.Cli.Tests;

/// <summary>inspect and simulate with JBeam parts: the parts as written, the root (--part), a configuration (--config, --slot), folders.</summary>
[NonParallelizable]
public class PartsCommandTests
{
    static (int code, string output, string errors) Run(params string[] args) => Cli.Run(args);

    string m_Dir;

    [SetUp]
    public void CreateFolder()
    {
        m_Dir = Path.Combine(Path.GetTempPath(), "openpbd-parts-cli-" + Guid.NewGuid().ToString("N"));
        Directory.CreateDirectory(m_Dir);
    }

    [TearDown]
    public void DeleteFolder() => Directory.Delete(m_Dir, true);

    string Write(string name, string text)
    {
        var path = Path.Combine(m_Dir, name);
        File.WriteAllText(path, text);
        return path;
    }

    /// <summary>
    /// A car: "car" (main) with slots wheel (default wheel_steel) and mod (empty); two wheels; a spare part. One row per line,
    /// each data row starting with its table's marker (n / b / t / q), so the test counts them from the text alone.
    /// </summary>
    static string Car()
    {
        var b = new StringBuilder("{\n");
        void Part(string name, string slotType, string slots, int nodes, int beams, int triangles, int quads, string prefix)
        {
            b.Append($"\"{name}\": {{\n\"slotType\": \"{slotType}\",\n");
            if (slots != null) b.Append(slots).Append(",\n");
            b.Append("\"nodes\": [\n[\"id\", \"posX\", \"posY\", \"posZ\"],\n{\"nodeWeight\": 3},\n");
            for (int i = 0; i < nodes; i++) b.Append($"[\"{prefix}{i}\", {i}, {i % 2}, {i % 3}],\n");
            b.Append("],\n\"beams\": [\n[\"id1:\", \"id2:\"],\n");
            for (int i = 0; i < beams; i++) b.Append($"[\"{prefix}{i % nodes}\", \"{prefix}{(i + 1) % nodes}\"],\n");
            b.Append("],\n\"triangles\": [\n[\"id1:\", \"id2:\", \"id3:\"],\n");
            for (int i = 0; i < triangles; i++) b.Append($"[\"{prefix}0\", \"{prefix}1\", \"{prefix}2\"],\n");
            b.Append("],\n\"quads\": [\n[\"id1:\", \"id2:\", \"id3:\", \"id4:\"],\n");
            for (int i = 0; i < quads; i++) b.Append($"[\"{prefix}0\", \"{prefix}1\", \"{prefix}2\", \"{prefix}3\"],\n");
            b.Append("]\n},\n");
        }
        Part("car", "main", "\"slots\": [[\"type\", \"default\", \"description\"], [\"wheel\", \"wheel_steel\", \"Wheel\"], [\"mod\", \"\", \"Mod\"]]", 5, 7, 2, 1, "c");
        Part("wheel_steel", "wheel", null, 4, 6, 1, 0, "w");
        Part("wheel_alloy", "wheel", null, 6, 9, 0, 2, "w");
        Part("spoiler", "mod", null, 3, 3, 0, 0, "s");
        b.Append("}\n");
        return b.ToString();
    }

    /// <summary>Data rows of each table of each part, counted from the text (not by the loader).</summary>
    static (int nodes, int beams, int triangles, int quads) Count(string text, string part)
    {
        var body = Regex.Match(text, $"\"{part}\": \\{{(.*?)\n\\}},", RegexOptions.Singleline).Groups[1].Value;
        int Rows(string table, int cells) =>
            Regex.Match(body, $"\"{table}\": \\[\n\\[[^\n]*\\],\n(.*?)\n\\]", RegexOptions.Singleline).Groups[1].Value
                 .Split('\n').Count(l => l.StartsWith("[\"") && l.Split(',').Length - 1 == cells);
        return (Rows("nodes", 4), Rows("beams", 2), Rows("triangles", 3), Rows("quads", 4));
    }

    [Test]
    public void InspectJsonGivesEveryPartsRowsAsWrittenAndWhatWasResolvedAndDropped()
    {
        string text = Car();
        var path = Write("car.jbeam", text);
        var (code, output, _) = Run("inspect", path, "--json");
        Assert.That(code, Is.EqualTo(0), output);
        using var doc = JsonDocument.Parse(output);
        var root = doc.RootElement;
        var parts = root.GetProperty("partsInFiles").EnumerateArray().ToArray();
        Assert.That(parts.Select(p => p.GetProperty("name").GetString()), Is.EqualTo(new[] { "car", "wheel_steel", "wheel_alloy", "spoiler" }));
        int total = 0;
        foreach (var p in parts)
        {
            var expected = Count(text, p.GetProperty("name").GetString());
            Assert.That(expected.nodes, Is.GreaterThan(0), "the test's own count");
            var rows = p.GetProperty("rows");
            Assert.That((rows.GetProperty("nodes").GetInt32(), rows.GetProperty("beams").GetInt32(), rows.GetProperty("triangles").GetInt32(), rows.GetProperty("quads").GetInt32()),
                        Is.EqualTo(expected), p.GetProperty("name").GetString());
            total += expected.nodes;
        }
        Assert.That(root.GetProperty("rowsTotal").GetProperty("nodes").GetInt32(), Is.EqualTo(total));
        Assert.That(parts[0].GetProperty("slotType").GetString(), Is.EqualTo("main"));
        var slots = parts[0].GetProperty("slots").EnumerateArray().ToArray();
        Assert.That(slots.Select(s => s.GetProperty("name").GetString() + ":" + s.GetProperty("default").GetString()), Is.EqualTo(new[] { "wheel:wheel_steel", "mod:" }));

        var resolved = root.GetProperty("resolved");
        Assert.That(resolved.GetProperty("root").GetString(), Is.EqualTo("car"));
        Assert.That(resolved.GetProperty("parts").EnumerateArray().Select(p => p.GetString()), Is.EqualTo(new[] { "car", "wheel_steel" }));
        var car = Count(text, "car");
        var steel = Count(text, "wheel_steel");
        Assert.That(resolved.GetProperty("nodes").GetInt32(), Is.EqualTo(car.nodes + steel.nodes));
        Assert.That(resolved.GetProperty("beams").GetInt32(), Is.EqualTo(car.beams + steel.beams));
        Assert.That(resolved.GetProperty("triangles").GetInt32(), Is.EqualTo(car.triangles + steel.triangles + 2 * (car.quads + steel.quads)), "a quad is two triangles");
        Assert.That(root.GetProperty("nodes").GetInt32(), Is.EqualTo(car.nodes + steel.nodes), "the particles");
        var dropped = root.GetProperty("dropped");
        Assert.That(dropped.GetProperty("unusedParts").EnumerateArray().Select(p => p.GetString()), Is.EqualTo(new[] { "wheel_alloy", "spoiler" }));
        var empty = dropped.GetProperty("emptySlots").EnumerateArray().Single();
        Assert.That(empty.GetProperty("slot").GetString(), Is.EqualTo("mod"));
        Assert.That(empty.GetProperty("reason").GetString(), Is.EqualTo("no default"));
        Assert.That(dropped.GetProperty("duplicateNodes").GetInt32(), Is.EqualTo(0), "the wheels share node ids but only one is assembled");
    }

    [Test]
    public void InspectListsThePartsBeforeTheAssembly()
    {
        var (code, output, _) = Run("inspect", Write("car.jbeam", Car()));
        Assert.That(code, Is.EqualTo(0));
        StringAssert.Contains("wheel_alloy   slotType wheel   6 nodes, 9 beams, 0 triangles, 2 quads", output);
        StringAssert.Contains("slot wheel -> wheel_steel", output);
        StringAssert.Contains("car.mod -> (empty: no default)", output);
        StringAssert.Contains("unused      2: wheel_alloy, spoiler", output);
        Assert.That(output.IndexOf("parts in the files", StringComparison.Ordinal), Is.LessThan(output.IndexOf("root ", StringComparison.Ordinal)));
    }

    [Test]
    public void ConfigSlotAndPartChooseTheParts()
    {
        var car = Write("car.jbeam", Car());
        var pc = Write("sport.pc", "{\n\"format\": 2,\n\"model\": \"car\",\n\"parts\": {\n\"wheel\": \"wheel_alloy\",\n\"mod\": \"spoiler\"\n},\n\"vars\": {}\n}");
        using (var doc = JsonDocument.Parse(Run("inspect", car, "--json", "--config", pc).output))
            Assert.That(doc.RootElement.GetProperty("resolved").GetProperty("parts").EnumerateArray().Select(p => p.GetString()), Is.EqualTo(new[] { "car", "wheel_alloy", "spoiler" }));
        using (var doc = JsonDocument.Parse(Run("inspect", car, "--json", "--config", pc, "--slot", "mod=", "--slot", "wheel=wheel_steel").output))
            Assert.That(doc.RootElement.GetProperty("resolved").GetProperty("parts").EnumerateArray().Select(p => p.GetString()), Is.EqualTo(new[] { "car", "wheel_steel" }),
                        "--slot after --config; every --slot counts, not only the last");
        using (var doc = JsonDocument.Parse(Run("inspect", car, "--json", "--part", "spoiler").output))
        {
            Assert.That(doc.RootElement.GetProperty("resolved").GetProperty("root").GetString(), Is.EqualTo("spoiler"));
            Assert.That(doc.RootElement.GetProperty("nodes").GetInt32(), Is.EqualTo(3));
        }
        var (simulated, output, errors) = Run("simulate", car, "--frames", "2", "--part", "wheel_alloy");
        Assert.That(simulated, Is.EqualTo(0), errors);
        StringAssert.Contains("particles   6", output);
    }

    [Test]
    public void TheReportRecordsTheAssemblyOptionsGiven()
    {
        var car = Write("car.jbeam", Car());
        var pc = Write("sport.pc", "{\"format\": 2, \"model\": \"car\", \"parts\": {\"wheel\": \"wheel_alloy\"}, \"vars\": {}}");
        var report = Path.Combine(m_Dir, "report.json");
        var (code, _, errors) = Run("simulate", car, "--frames", "1", "--report", report, "--part", "car", "--config", pc, "--slot", "mod=spoiler", "--slot", "wheel=wheel_steel");
        Assert.That(code, Is.EqualTo(0), errors);
        using (var doc = JsonDocument.Parse(File.ReadAllText(report)))
        {
            var settings = doc.RootElement.GetProperty("settings");
            Assert.That(settings.GetProperty("part").GetString(), Is.EqualTo("car"));
            Assert.That(settings.GetProperty("config").GetString(), Is.EqualTo(pc));
            Assert.That(settings.GetProperty("slot").EnumerateArray().Select(e => e.GetString()), Is.EqualTo(new[] { "mod=spoiler", "wheel=wheel_steel" }));
        }
        (code, _, errors) = Run("simulate", car, "--frames", "1", "--report", report);
        Assert.That(code, Is.EqualTo(0), errors);
        using (var doc = JsonDocument.Parse(File.ReadAllText(report)))
        {
            var settings = doc.RootElement.GetProperty("settings");
            foreach (var key in new[] { "part", "config", "slot" })
                Assert.That(settings.TryGetProperty(key, out _), Is.False, key + " only when given");
            Assert.That(settings.GetProperty("frames").GetInt32(), Is.EqualTo(1));
        }
    }

    [Test]
    public void BadPartsOptionsAreMessagesOrUsageErrors()
    {
        var car = Write("car.jbeam", Car());
        var (code, output, _) = Run("inspect", car, "--part", "truck");
        Assert.That(code, Is.EqualTo(1));
        StringAssert.Contains("--part truck: root part \"truck\" is not in the loaded files", output);
        var broken = Write("broken.pc", "{\n\"parts\": {\n\"wheel\": [\n");
        (code, output, _) = Run("inspect", car, "--config", broken);
        Assert.That(code, Is.EqualTo(1), "an unreadable configuration is an error, not silently the defaults");
        StringAssert.Contains("broken.pc(", output);
        var wrong = Write("wrong.pc", "{\"format\": 2,\n\"parts\": {\"wheel\": \"spoiler\"}}");
        (code, output, _) = Run("inspect", car, "--config", wrong);
        Assert.That(code, Is.EqualTo(0));
        StringAssert.Contains("wrong.pc(2,", output);
        StringAssert.Contains("does not fit", output);
        Assert.That(Run("inspect", car, "--slot", "wheel").code, Is.EqualTo(2), "SLOT=PART");
        Assert.That(Run("simulate", car, "--part").code, Is.EqualTo(2));
        var (missing, _, errors) = Run("simulate", car, "--config", Path.Combine(m_Dir, "none.pc"));
        Assert.That(missing, Is.EqualTo(1));
        StringAssert.Contains("cannot read configuration", errors);
    }

    [Test]
    public void FoldersSayWhatTheyHold()
    {
        var (code, output, _) = Run("inspect", m_Dir);
        Assert.That(code, Is.EqualTo(1));
        StringAssert.Contains("folder holds no .jbeam files", output);
        StringAssert.Contains("it is empty", output);
        Assert.That(output, Does.Not.Contain("no nodes were loaded"));
        Write("chain.json", "{}");
        (code, output, _) = Run("inspect", m_Dir);
        StringAssert.Contains("found 1 .json file", output);
        Write("car.jbeam", Car());
        Write("sport.pc", "{\"format\": 2, \"parts\": {}}");
        (code, output, _) = Run("inspect", m_Dir);
        Assert.That(code, Is.EqualTo(0), output);
        StringAssert.Contains("1 .json file not read (chain.json)", output);
        StringAssert.Contains("configurations found (give one with --config): " + Path.Combine(m_Dir, "sport.pc"), output);
    }

    [Test]
    public void AFolderWithASymbolicLinkLoopIsReadOnceWithoutDuplicateParts()
    {
        var sub = Directory.CreateDirectory(Path.Combine(m_Dir, "sub")).FullName;
        File.WriteAllText(Path.Combine(sub, "car.jbeam"), Car());
        Directory.CreateSymbolicLink(Path.Combine(sub, "loop"), m_Dir); // sub/loop -> the folder itself
        var (code, output, errors) = Run("inspect", m_Dir);
        Assert.That(code, Is.EqualTo(0), errors);
        Assert.That(output + errors, Does.Not.Contain("is also defined in"), "the loop is not followed");
        var read = OpenPbd.IO.BodyReader.ReadPath(m_Dir);
        Assert.That(read.JBeamModel.Parts.Count, Is.EqualTo(4));
        Assert.That(read.Warnings.Where(w => w.Message.Contains("also defined")), Is.Empty);
    }
}
