using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;
using System.Linq;
using System.Text;
using NUnit.Framework;
using OpenPbd.Dynamics;
using OpenPbd.IO;
using OpenPbd.Solver;

namespace OpenPbd.Editor.Tests.IO
{
    /// <summary>
    /// The streaming JSON reader: large bodies, any property order, clear messages for empty, truncated and trailing text,
    /// and one error per problem (a rejected particle's sticks are skipped with a warning that names it).
    /// </summary>
    public class ParticleConfigStreamingTests
    {
        static ConfigReadResult Read(string json) => ParticleConfigReader.Read(json, "s.json");

        const string Particles = @"""particles"": [ { ""id"": ""p0"", ""position"": [0, 1, 0], ""fixed"": true },
                 { ""id"": ""p1"", ""position"": [0, 0.5, 0], ""velocity"": [1, 0, 0] },
                 { ""id"": ""p2"", ""position"": [0.3, 0.5, 0.4], ""mass"": 3 } ]";
        const string Sticks = @"""sticks"": [ { ""a"": ""p0"", ""b"": ""p1"" }, { ""a"": ""p1"", ""b"": ""p2"", ""stiffness"": 0.5 }, { ""a"": ""p0"", ""b"": ""p2"", ""restLength"": 0.2, ""kind"": ""compressionOnly"" } ]";
        const string Defaults = @"""defaults"": { ""mass"": 2, ""compliance"": 0.001, ""damping"": 0.5, ""kind"": ""tensionOnly"" }";
        const string Solver = @"""solver"": { ""dt"": 0.02, ""substeps"": 4 }";
        const string Head = @"""format"": ""openpbd-softbody"", ""version"": 1";

        static string Doc(params string[] parts) => "{ " + string.Join(",\n", parts) + " }";

        static (string, string) Unpack(ConfigMessage m) => (m.Path, m.Message);

        [Test]
        public void PropertiesMayComeInAnyOrder()
        {
            var canonical = Read(Doc(Head, Solver, Defaults, Particles, Sticks));
            Assert.That(canonical.Errors, Is.Empty);
            foreach (var order in new[]
                     {
                         Doc(Sticks, Particles, Defaults, Solver, Head),
                         Doc(Particles, Sticks, Head, Defaults, Solver),
                         Doc(Sticks, Defaults, Head, Particles, Solver),
                     })
            {
                var r = Read(order);
                Assert.That(r.Errors.Select(e => e.ToString()), Is.Empty, order);
                var a = canonical.Config;
                var b = r.Config;
                Assert.That(b.ParticleIds, Is.EqualTo(a.ParticleIds));
                Assert.That(b.Particles.Select(p => (p.Position, p.Velocity, p.Mass)), Is.EqualTo(a.Particles.Select(p => (p.Position, p.Velocity, p.Mass))));
                Assert.That(b.Sticks.Select(s => (s.A, s.B, s.RestLength, s.Compliance, s.Stiffness, s.Damping, s.Kind, s.Model)),
                    Is.EqualTo(a.Sticks.Select(s => (s.A, s.B, s.RestLength, s.Compliance, s.Stiffness, s.Damping, s.Kind, s.Model))));
                Assert.That(b.Pins.Select(p => p.Particle), Is.EqualTo(new[] { 0 }));
                Assert.That(b.Solver.Substeps, Is.EqualTo(4));
            }
            var c = canonical.Config;
            Assert.That(c.Particles[0].Mass, Is.EqualTo(2f), "defaults.mass, given after the particles in the other orders");
            Assert.That(c.Particles[2].Mass, Is.EqualTo(3f));
            Assert.That(c.Sticks[0].Model, Is.EqualTo(StickModel.Xpbd), "defaults.compliance selects XPBD");
            Assert.That(c.Sticks[0].Compliance, Is.EqualTo(0.001f));
            Assert.That(c.Sticks[0].Kind, Is.EqualTo(StickKind.TensionOnly));
            Assert.That(c.Sticks[1].Model, Is.EqualTo(StickModel.Pbd));
            Assert.That(c.Sticks[2].Kind, Is.EqualTo(StickKind.CompressionOnly));
            Assert.That(c.Sticks[0].RestLength, Is.EqualTo(0.5f).Within(1e-6f), "rest length from the positions, read after the sticks in some orders");
        }

        [Test]
        public void WithoutASolverSectionTheDefaultSettingsApply()
        {
            var r = Read(Doc(Head, Particles));
            Assert.That(r.Errors, Is.Empty);
            Assert.That(r.Config.Solver.Dt, Is.EqualTo(SolverSettings.Default.Dt));
            Assert.That(r.Config.Solver.Substeps, Is.EqualTo(SolverSettings.Default.Substeps));
        }

        [Test]
        public void AnUnknownIdInSticksReadBeforeTheParticlesIsLocated()
        {
            var r = Read(Doc(Head, Sticks.Replace(@"""b"": ""p2"", ""stiffness""", @"""b"": ""p9"", ""stiffness"""), Particles));
            Assert.That(r.Errors.Count, Is.EqualTo(1));
            Assert.That(Unpack(r.Errors[0]), Is.EqualTo(("sticks[1].b", "unknown particle id \"p9\"")));
            Assert.That(r.Errors[0].Line, Is.EqualTo(2));
            Assert.That(r.Errors[0].Column, Is.GreaterThan(0));
        }

        static string Grid(int width, out int sticks)
        {
            var ci = CultureInfo.InvariantCulture;
            var sb = new StringBuilder("{ \"format\": \"openpbd-softbody\", \"version\": 1,\n\"particles\": [\n");
            for (int i = 0; i < width * width; i++)
                sb.Append(i == 0 ? "" : ",\n").Append("{\"id\": \"n").Append(i.ToString(ci)).Append("\", \"position\": [")
                  .Append((i % width).ToString(ci)).Append(", 0, ").Append((i / width).ToString(ci)).Append(i == 0 ? "], \"fixed\": true}" : "]}");
            sb.Append("],\n\"sticks\": [\n");
            sticks = 0;
            for (int i = 0; i < width * width; i++)
            {
                if ((i + 1) % width != 0) { sb.Append(sticks++ == 0 ? "" : ",\n").Append("{\"a\": \"n").Append(i.ToString(ci)).Append("\", \"b\": \"n").Append((i + 1).ToString(ci)).Append("\"}"); }
                if (i + width < width * width) { sb.Append(sticks++ == 0 ? "" : ",\n").Append("{\"a\": \"n").Append(i.ToString(ci)).Append("\", \"b\": \"n").Append((i + width).ToString(ci)).Append("\", \"compliance\": 0.5}"); }
            }
            return sb.Append("]\n}\n").ToString();
        }

        [Test]
        public void ALargeBodyReadsCorrectlyFromAFileWithProgress()
        {
            string text = Grid(317, out int stickCount); // 100 489 particles, 200 344 sticks, about 9 MB
            Assert.That(stickCount, Is.GreaterThan(200000), "fixture");
            string path = Path.Combine(Path.GetTempPath(), $"openpbd-large-{System.Guid.NewGuid():N}.json");
            File.WriteAllText(path, text);
            try
            {
                var calls = new List<(long read, long total)>();
                var r = ParticleConfigReader.ReadFile(path, (read, total) => calls.Add((read, total)));
                Assert.That(r.Errors.Concat(r.Warnings).Select(m => m.ToString()), Is.Empty);
                var c = r.Config;
                Assert.That(c.Particles.Count, Is.EqualTo(317 * 317));
                Assert.That(c.Sticks.Count, Is.EqualTo(stickCount));
                Assert.That(c.Pins.Count, Is.EqualTo(1));
                Assert.That(c.ParticleIds[12345], Is.EqualTo("n12345"));
                Assert.That(c.Particles[12345].Position.x, Is.EqualTo(12345 % 317));
                Assert.That(c.Particles[12345].Position.z, Is.EqualTo(12345 / 317));
                Assert.That(c.Particles[12345].Mass, Is.EqualTo(1f), "the format's default mass");
                var last = c.Sticks[c.Sticks.Count - 1];
                Assert.That((last.A, last.B), Is.EqualTo((317 * 317 - 2, 317 * 317 - 1)));
                Assert.That(c.Sticks.All(s => s.RestLength == 1f), Is.True, "grid neighbours are 1 m apart");
                Assert.That(c.Sticks.Count(s => s.Compliance == 0.5f), Is.EqualTo(317 * 316), "the vertical sticks");

                long size = new FileInfo(path).Length;
                Assert.That(calls.Count, Is.GreaterThanOrEqualTo(2));
                Assert.That(calls.Count, Is.LessThanOrEqualTo(size / (1 << 20) + 2), "at most once per megabyte, and at the end");
                Assert.That(calls.All(x => x.total == size), Is.True);
                for (int i = 1; i < calls.Count; i++) Assert.That(calls[i].read, Is.GreaterThan(calls[i - 1].read));
                Assert.That(calls[calls.Count - 1].read, Is.EqualTo(size));
            }
            finally { File.Delete(path); }
        }

        // ---- empty, wrong, truncated and trailing text ----

        [TestCase("", "the file is empty: expected a JSON object {\"format\": \"openpbd-softbody\"")]
        [TestCase(" \n\t\n", "the file holds only whitespace: expected a JSON object")]
        [TestCase("// nothing\n", "the file holds only comments and whitespace")]
        [TestCase("[]", "the root must be an object, got an array: expected a JSON object")]
        [TestCase("42", "the root must be an object, got an integer")]
        public void EmptyOrWrongRootSaysWhatWasExpected(string text, string message)
        {
            var r = Read(text);
            Assert.That(r.Errors.Count, Is.EqualTo(1));
            Assert.That(r.Errors[0].Message, Does.StartWith(message));
            Assert.That(r.Errors[0].Line, Is.GreaterThanOrEqualTo(1));
            Assert.That(r.Errors[0].Column, Is.GreaterThanOrEqualTo(1));
        }

        [TestCase("{ \"format\": \"openpbd-softbody\", \"version\": 1,\n \"particles\": [ { \"id\": \"p0\", \"position\": [0, 1", "particles[0].position", "array", 2)]
        [TestCase("{ \"format\": \"openpbd-softbody\", \"version\": 1,\n \"particles\": [ { \"id\": \"p0\", \"position\": [0, 1, 0] }", "particles", "array", 2)]
        [TestCase("{ \"format\": \"openpbd-softbody\", \"version\": 1,\n \"particles\": [ { \"id\": \"p0\", \"position\": [0, 1, 0]", "particles[0]", "object", 2)]
        [TestCase("{ \"format\": \"openpbd-softbody\",\n \"version\": 1", "the root object", "object", 2)]
        [TestCase("{ \"format\": \"openpbd-softbody\", \"version\": 1,\n \"particles\": [ { \"id\": \"p0", "particles[0].id", "string", 2)]
        public void ATruncatedFileSaysWhereItEnds(string text, string inside, string kind, int line)
        {
            var r = Read(text);
            Assert.That(r.Errors.Count, Is.EqualTo(1), string.Join("\n", r.Errors));
            Assert.That(r.Errors[0].Message, Is.EqualTo($"the file ends inside {inside} (unterminated {kind})"));
            Assert.That(r.Errors[0].Line, Is.EqualTo(line));
        }

        [TestCase("trailing")]
        [TestCase("{}")]
        [TestCase("]")]
        public void ContentAfterTheRootIsLocatedWithTheRootsEnd(string garbage)
        {
            var r = Read(Doc(Head, Particles) + "\n" + garbage);
            Assert.That(r.Errors.Count, Is.EqualTo(1), string.Join("\n", r.Errors));
            Assert.That(r.Errors[0].Message, Does.StartWith("content after the root object, which ends at line 4, column"));
            Assert.That(r.Errors[0].Line, Is.EqualTo(5));
        }

        [Test]
        public void ARepeatedPropertyIsAnErrorAndReadingGoesOn()
        {
            var r = Read(Doc(Head, Particles.Replace(@"""mass"": 3", @"""mass"": 3, ""mass"": 4"), Sticks.Replace("0.5", "7")));
            Assert.That(r.Errors.Select(Unpack), Is.EqualTo(new[]
            {
                ("particles[2].mass", "duplicate property \"mass\" (first at line 4, column 67); the second is ignored"),
                ("sticks[1].stiffness", "stiffness must be in [0, 1], got 7"),
            }));
        }

        // ---- one problem, one error ----

        [TestCase(@"""position"": [0, 0.5, 0]", @"""position"": [NaN, 0.5, 0]", "particles[1].position[0]", "position[0] must be finite, got NaN")]
        [TestCase(@"""position"": [0, 0.5, 0]", @"""position"": [3e38, 0.5, 0]", "particles[1].position[0]", "position[0] must be within")]
        [TestCase(@"""position"": [0, 0.5, 0], ", "", "particles[1]", "missing required \"position\"")]
        [TestCase(@"""velocity"": [1, 0, 0]", @"""velocity"": [1e30, 0, 0]", "particles[1].velocity[0]", "velocity[0] must be within")]
        [TestCase(@"""velocity"": [1, 0, 0]", @"""velocity"": [1, 0, 0], ""mass"": 0", "particles[1].mass", "mass must be positive")]
        [TestCase(@"""velocity"": [1, 0, 0]", @"""velocity"": [1, 0, 0], ""radius"": -1", "particles[1].radius", "radius must be >= 0")]
        public void ARejectedParticlesSticksAreSkippedWithAWarningNamingIt(string find, string replace, string path, string message)
        {
            Assert.That(Particles, Does.Contain(find), "fixture");
            foreach (var doc in new[] { Doc(Head, Particles.Replace(find, replace), Sticks), Doc(Head, Sticks, Particles.Replace(find, replace)) })
            {
                var r = Read(doc);
                Assert.That(r.Errors.Count, Is.EqualTo(1), string.Join("\n", r.Errors));
                Assert.That(r.Errors[0].Path, Is.EqualTo(path));
                Assert.That(r.Errors[0].Message, Does.StartWith(message));
                Assert.That(r.Warnings.Select(Unpack), Is.EqualTo(new[]
                {
                    ("sticks[0].b", "particle \"p1\" was rejected (see particles[1]); the stick is skipped"),
                    ("sticks[1].a", "particle \"p1\" was rejected (see particles[1]); the stick is skipped"),
                }));
            }
        }

        [Test]
        public void IntegersBeyondLongAreReportedNotThrown()
        {
            var r = Read(Doc(Head, @"""solver"": { ""substeps"": 100000000000000000000000 }", Particles.Replace(@"""mass"": 3", @"""mass"": 100000000000000000000000000000000000000000000")));
            Assert.That(r.Errors.Select(Unpack), Is.EqualTo(new[]
            {
                ("solver.substeps", "substeps is out of range: 100000000000000000000000"),
                ("particles[2].mass", "mass is too large for float32 (beyond +-3.4e38), got 100000000000000000000000000000000000000000000"),
            }));
        }

        [Test]
        public void ADuplicateIdIsOneErrorAndSticksUseTheFirst()
        {
            var r = Read(Doc(Head, Particles.Replace(@"""id"": ""p2""", @"""id"": ""p1"""), @"""sticks"": [ { ""a"": ""p0"", ""b"": ""p1"" } ]"));
            Assert.That(r.Errors.Select(Unpack), Is.EqualTo(new[] { ("particles[2].id", "duplicate particle id \"p1\" (first at particles[1])") }));
            Assert.That(r.Warnings, Is.Empty);
        }

        [TestCase(@"""particles"": 3", "particles must be an array, got an integer")]
        [TestCase(@"""particles"": null", "missing required \"particles\"")]
        [TestCase(@"""particlez"": []", "missing required \"particles\"")]
        public void WithoutUsableParticlesTheSticksAreNotCheckedOneByOne(string particles, string message)
        {
            foreach (var doc in new[] { Doc(Head, particles, Sticks), Doc(Head, Sticks, particles) })
            {
                var r = Read(doc);
                Assert.That(r.Errors.Select(e => e.Message), Is.EqualTo(new[] { message }));
            }
        }

        [TestCase(@"""mass"": 2", @"""mass"": 0", "defaults.mass", "mass must be positive, got 0")]
        [TestCase(@"""compliance"": 0.001", @"""compliance"": -1", "defaults.compliance", "compliance must be >= 0, got -1")]
        [TestCase(@"""damping"": 0.5", @"""damping"": -1", "defaults.damping", "damping must be >= 0, got -1")]
        [TestCase(@"""damping"": 0.5", @"""damping"": 0.5, ""stiffness"": 2", "defaults.stiffness", "stiffness must be in [0, 1], got 2")]
        public void ABadDefaultIsOneErrorAtTheDefaults(string find, string replace, string path, string message)
        {
            Assert.That(Defaults, Does.Contain(find), "fixture");
            var r = Read(Doc(Head, Defaults.Replace(find, replace), Particles, Sticks));
            Assert.That(r.Errors.Select(Unpack), Is.EqualTo(new[] { (path, message) }));
        }

        /// <summary>
        /// A stick that gives only its ends takes a shorter path than one that gives more. Every stick given a null damping
        /// as well (the same stick) takes the general one: both reads must agree on every stick and every message, over
        /// ids that follow the "p0, p1, ..." pattern and ids that do not, sticks before and after the particles, and a
        /// coincident pair; and, in a file that fails, on the errors and warnings of a stick joining a particle to itself,
        /// an unknown id, an integer id and a rejected particle's stick.
        /// </summary>
        [TestCase("p", false)]
        [TestCase("n", true)]
        public void AStickGivingOnlyItsEndsReadsAsTheGeneralPathReadsIt(string prefix, bool shuffledIds)
        {
            var random = new System.Random(7);
            const int count = 60;
            var ids = Enumerable.Range(0, count).Select(i => prefix + i.ToString(CultureInfo.InvariantCulture)).ToArray();
            if (shuffledIds) ids = ids.OrderBy(_ => random.Next()).ToArray();
            string Particles(bool rejectOne)
            {
                var sb = new StringBuilder("\"particles\": [\n");
                for (int i = 0; i < count; i++)
                {
                    // Particles 10 and 11 coincide; particle 20 may be rejected (a negative radius).
                    double x = i == 11 ? 10 : i, y = i == 10 || i == 11 ? 0.25 : random.NextDouble();
                    string radius = rejectOne && i == 20 ? ", \"radius\": -1" : "";
                    sb.Append(FormattableString.Invariant($"  {{ \"id\": \"{ids[i]}\", \"position\": [{x}, {y}, 0]{radius} }}{(i + 1 < count ? "," : "")}\n"));
                }
                return sb.Append("]").ToString();
            }
            string Id(int i) => "\"" + ids[i] + "\"";
            var ends = new List<(string a, string b)>();
            for (int i = 0; i < 150; i++)
            {
                int a = random.Next(count), b = (a + 1 + random.Next(count - 1)) % count;
                if (a != 20 && b != 20) ends.Add((Id(a), Id(b)));
            }
            ends.Add((Id(10), Id(11)));
            var faults = new List<(string a, string b)> { (Id(3), Id(3)), (Id(4), "\"nobody\""), (Id(20), Id(5)), (Id(6), "7") };
            string Sticks(IEnumerable<(string a, string b)> list, string extra) =>
                "\"sticks\": [\n" + string.Join(",\n", list.Select(e => $"  {{ \"a\": {e.a}, \"b\": {e.b}{extra} }}")) + "\n]";

            foreach (bool particlesFirst in new[] { true, false })
            {
                foreach (bool faulty in new[] { false, true })
                {
                    string particles = Particles(faulty);
                    var list = faulty ? ends.Concat(faults) : ends;
                    string Document(string extra) => particlesFirst
                        ? Doc(Head, Defaults, particles, Sticks(list, extra))
                        : Doc(Head, Defaults, Sticks(list, extra), particles);
                    var shortPath = Read(Document(""));
                    var general = Read(Document(", \"damping\": null"));
                    Assert.That(shortPath.Errors.Select(m => m.ToString()), Is.EqualTo(general.Errors.Select(m => m.ToString())));
                    Assert.That(shortPath.Warnings.Select(m => m.ToString()), Is.EqualTo(general.Warnings.Select(m => m.ToString())));
                    Assert.That(shortPath.Warnings.Any(m => m.Message.StartsWith("zero-length stick")), Is.True, "fixture: the coincident pair");
                    if (faulty)
                    {
                        Assert.That(shortPath.Errors.Count, Is.EqualTo(4), "fixture: the radius, the stick to itself, the unknown and the integer id");
                        continue;
                    }
                    Assert.That(shortPath.Config.Sticks.Count, Is.EqualTo(ends.Count));
                    Assert.That(shortPath.Config.Sticks.Select(s => (s.A, s.B, s.RestLength, s.Compliance, s.Stiffness, s.Damping, s.Kind, s.Model)),
                        Is.EqualTo(general.Config.Sticks.Select(s => (s.A, s.B, s.RestLength, s.Compliance, s.Stiffness, s.Damping, s.Kind, s.Model))));
                }
            }
        }
    }
}
