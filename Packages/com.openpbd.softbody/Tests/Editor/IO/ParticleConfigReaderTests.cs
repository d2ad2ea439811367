using System.IO;
using System.Linq;
using NUnit.Framework;
using OpenPbd.Dynamics;
using OpenPbd.IO;
using OpenPbd.Solver;
using Unity.Mathematics;

namespace OpenPbd.Editor.Tests.IO
{
    public class ParticleConfigReaderTests
    {
        const string Valid = @"{ ""format"": ""openpbd-softbody"", ""version"": 1,
  ""solver"":   { ""dt"": 0.02, ""substeps"": 4, ""iterations"": 2, ""gravity"": [0, -10, 0], ""drag"": 0, ""maxSpeed"": 100, ""mode"": ""colored"" },
  ""defaults"": { ""mass"": 2, ""compliance"": 0.001, ""damping"": 0.5 },
  ""particles"": [ { ""id"": ""p0"", ""position"": [0, 1, 0], ""fixed"": true },
                   { ""id"": ""p1"", ""position"": [0, 0.5, 0], ""mass"": 1, ""velocity"": [1, 0, 0] },
                   { ""id"": ""p2"", ""position"": [0.3, 0.5, 0.4] } ],
  ""sticks"":    [ { ""a"": ""p0"", ""b"": ""p1"" },
                   { ""a"": ""p1"", ""b"": ""p2"", ""stiffness"": 0.5, ""kind"": ""tensionOnly"" },
                   { ""a"": ""p0"", ""b"": ""p2"", ""restLength"": 0.2, ""compliance"": 0, ""stiffness"": 1 } ] }";

        static ConfigReadResult Read(string json) => ParticleConfigReader.Read(json, "test.json");

        static ConfigMessage OnlyError(string json)
        {
            var r = Read(json);
            Assert.That(r.Succeeded, Is.False, "nothing half-built is returned");
            Assert.That(r.Config, Is.Null);
            Assert.That(r.Errors.Count, Is.GreaterThanOrEqualTo(1));
            return r.Errors[0];
        }

        [Test]
        public void ValidDocumentBuildsTheGraph()
        {
            var r = Read(Valid);
            Assert.That(r.Errors, Is.Empty);
            var c = r.Config;
            Assert.That(c.Solver.Dt, Is.EqualTo(0.02f));
            Assert.That(c.Solver.Substeps, Is.EqualTo(4));
            Assert.That(c.Solver.Mode, Is.EqualTo(SolverMode.Colored));
            Assert.That(c.Solver.Gravity.y, Is.EqualTo(-10f));
            Assert.That(c.ParticleIds, Is.EqualTo(new[] { "p0", "p1", "p2" }));
            Assert.That(c.Particles[0].Mass, Is.EqualTo(2f), "defaults.mass");
            Assert.That(c.Particles[1].Velocity.x, Is.EqualTo(1f));
            Assert.That(c.Pins.Count, Is.EqualTo(1));
            Assert.That(c.Pins[0].Particle, Is.EqualTo(0));
            Assert.That(c.Sticks[0].RestLength, Is.EqualTo(0.5f).Within(1e-6f), "rest length defaults to the initial distance");
            Assert.That(c.Sticks[0].Model, Is.EqualTo(StickModel.Xpbd));
            Assert.That(c.Sticks[0].Compliance, Is.EqualTo(0.001f));
            Assert.That(c.Sticks[0].Damping, Is.EqualTo(0.5f));
            Assert.That(c.Sticks[1].Model, Is.EqualTo(StickModel.Pbd), "a stick's own stiffness selects PBD");
            Assert.That(c.Sticks[1].Kind, Is.EqualTo(StickKind.TensionOnly));
            Assert.That(c.Sticks[2].Model, Is.EqualTo(StickModel.Xpbd), "compliance wins over stiffness");
            Assert.That(c.Sticks[2].RestLength, Is.EqualTo(0.2f));
            Assert.That(r.Warnings.Any(w => w.Path == "sticks[2].stiffness" && w.Message.Contains("compliance (XPBD) wins")), Is.True);
        }

        [Test]
        public void SimulationStartsWithTheFileVelocities()
        {
            using var sim = Read(Valid).Config.CreateSimulation();
            var s = sim.Settings;
            s.Gravity = float3.zero;
            sim.Settings = s;
            Assert.That(sim.Velocity(1).x, Is.EqualTo(1f).Within(1e-6f));
            Assert.That(sim.System.InverseMasses[0], Is.EqualTo(0f), "fixed particle is pinned");
        }

        [Test]
        public void UnknownParticleIdIsReportedWithPathLineAndColumn()
        {
            var e = OnlyError(Valid.Replace(@"{ ""a"": ""p1"", ""b"": ""p2"", ""stiffness""", @"{ ""a"": ""p1"", ""b"": ""p9"", ""stiffness"""));
            Assert.That(e.Path, Is.EqualTo("sticks[1].b"));
            Assert.That(e.Message, Does.Contain("unknown particle id \"p9\""));
            Assert.That(e.Line, Is.EqualTo(8));
            Assert.That(e.Column, Is.GreaterThan(0));
            Assert.That(e.ToString(), Does.StartWith("test.json(8,"));
        }

        [Test]
        public void DuplicateParticleIdIsAnError()
        {
            var e = OnlyError(Valid.Replace(@"""id"": ""p2""", @"""id"": ""p1"""));
            Assert.That(e.Message, Does.Contain("duplicate particle id \"p1\""));
            Assert.That(e.Path, Is.EqualTo("particles[2].id"));
        }

        [TestCase(@"""position"": [0, 0.5, 0], ""mass"": 1,", @"""mass"": 1,", "particles[1]", "missing required \"position\"")]
        [TestCase(@"""substeps"": 4", @"""substeps"": 4.5", "solver.substeps", "must be an integer")]
        [TestCase(@"""substeps"": 4", @"""substeps"": 0", "solver.substeps", "substeps must be at least 1, got 0")]
        [TestCase(@"""dt"": 0.02", @"""dt"": -0.02", "solver.dt", "dt must be positive")]
        [TestCase(@"""mass"": 1,", @"""mass"": ""heavy"",", "particles[1].mass", "must be a number, got \"heavy\"")]
        [TestCase(@"""mass"": 1,", @"""mass"": 0,", "particles[1].mass", "mass must be positive")]
        [TestCase(@"""gravity"": [0, -10, 0]", @"""gravity"": [0, -10]", "solver.gravity", "array of 3 numbers")]
        [TestCase(@"""kind"": ""tensionOnly""", @"""kind"": ""sideways""", "sticks[1].kind", "kind must be")]
        [TestCase(@"""format"": ""openpbd-softbody""", @"""format"": ""jbeam""", "format", "format must be")]
        [TestCase(@"""version"": 1", @"""version"": 2", "version", "not supported")]
        [TestCase(@"""b"": ""p1"" }", @"""b"": ""p0"" }", "sticks[0].b", "to itself")]
        public void WrongOrMissingFieldsAreReported(string find, string replace, string path, string message)
        {
            Assert.That(Valid, Does.Contain(find), "fixture");
            var e = OnlyError(Valid.Replace(find, replace));
            Assert.That(e.Path, Is.EqualTo(path));
            Assert.That(e.Message, Does.Contain(message));
            Assert.That(e.Line, Is.GreaterThan(0));
        }

        [Test]
        public void MalformedJsonReportsItsLine()
        {
            var e = OnlyError(Valid.Replace(@"""iterations"": 2,", @"""iterations"" 2,"));
            Assert.That(e.Line, Is.EqualTo(2));
            Assert.That(e.Message, Does.StartWith("invalid JSON"));
        }

        [Test]
        public void DuplicatePropertyIsAnError() =>
            Assert.That(OnlyError(Valid.Replace(@"""drag"": 0,", @"""drag"": 0, ""drag"": 1,")).Message, Does.Contain("drag"));

        [Test]
        public void UnknownPropertiesAndZeroLengthSticksAreWarnings()
        {
            var r = Read(Valid.Replace(@"""drag"": 0,", @"""dragg"": 0,").Replace(@"""restLength"": 0.2,", @"""restLength"": 0,"));
            Assert.That(r.Succeeded, Is.True);
            Assert.That(r.Warnings.Any(w => w.Path == "solver.dragg" && w.Line == 2), Is.True);
            Assert.That(r.Warnings.Any(w => w.Path == "sticks[2]" && w.Message.Contains("zero-length")), Is.True);
        }

        [TestCase("")]
        [TestCase("[]")]
        [TestCase("{")]
        [TestCase("{ \"format\": \"openpbd-softbody\", \"version\": 1 }")]
        [TestCase("{ \"format\": \"openpbd-softbody\", \"version\": 1, \"particles\": [] } trailing")]
        public void GarbageNeverThrows(string json)
        {
            ConfigReadResult r = null;
            Assert.DoesNotThrow(() => r = Read(json));
            Assert.That(r.Succeeded, Is.False);
        }

        [Test]
        public void MissingFileIsAnErrorNotAnException()
        {
            var r = ParticleConfigReader.ReadFile(Path.Combine(Path.GetTempPath(), "no-such-openpbd-file.json"));
            Assert.That(r.Succeeded, Is.False);
            Assert.That(r.Errors[0].Message, Does.Contain("cannot read file"));
        }

        static string[] SampleFiles()
        {
            for (var d = new DirectoryInfo(TestContext.CurrentContext.TestDirectory); d != null; d = d.Parent)
            {
                var samples = Path.Combine(d.FullName, "Packages", "com.openpbd.softbody", "Samples~", "ParticleConfigurations");
                if (Directory.Exists(samples)) return Directory.GetFiles(samples, "*.json");
            }
            return new string[0];
        }

        [Test]
        public void ShippedSamplesLoadWithoutWarningsAndRunWithoutNaN()
        {
            var files = SampleFiles();
            if (files.Length == 0) Assert.Ignore("the package's Samples~ folder is not on disk (package installed from a registry)");
            foreach (var file in files)
            {
                var r = ParticleConfigReader.ReadFile(file);
                Assert.That(r.Errors.Concat(r.Warnings).Select(m => m.ToString()), Is.Empty, file);
                using var sim = r.Config.CreateSimulation();
                for (int f = 0; f < 120; f++) sim.Step();
                for (int i = 0; i < sim.System.ParticleCount; i++)
                    Assert.That(math.all(math.isfinite(sim.System.Positions[i])), Is.True, $"{file}: particle {i}");
            }
        }
    }
}
