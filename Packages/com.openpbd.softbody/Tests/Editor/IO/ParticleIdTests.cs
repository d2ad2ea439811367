using System.Linq;
using NUnit.Framework;
using OpenPbd.IO;

namespace OpenPbd.Editor.Tests.IO
{
    /// <summary>
    /// Particle ids resolve the same whether the file's ids follow one prefix and the index ("n0", "n1", ...), stop
    /// following it part way, or never do: duplicates, unknown ids and particles without an id are found either way.
    /// </summary>
    public class ParticleIdTests
    {
        static ConfigReadResult Read(string particleIds, string sticks)
        {
            var particles = string.Join(", ", particleIds.Split(' ').Select((id, i) =>
                id == "-" ? "3" : $"{{\"id\": {id}, \"position\": [{i}, 0, 0]}}"));
            return ParticleConfigReader.Read("{\"format\": \"openpbd-softbody\", \"version\": 1,\n\"particles\": [" + particles + "],\n\"sticks\": [" + sticks + "]}", "ids.json");
        }

        static string Stick(string a, string b) => $"{{\"a\": {a}, \"b\": {b}}}";

        static string[] Errors(ConfigReadResult r) => r.Errors.Select(e => e.Path + ": " + e.Message).ToArray();

        [Test]
        public void IdsOfOnePrefixAndTheIndexResolveByTheirNumber()
        {
            var r = Read("\"n0\" \"n1\" \"n2\"", string.Join(", ", Stick("\"n0\"", "\"n2\""), Stick("\"n1\"", "\"n3\""), Stick("\"n01\"", "\"n1\""),
                Stick("\"n\"", "\"n1\""), Stick("\"x1\"", "\"n1\""), Stick("\"1\"", "\"n2\"")));
            Assert.That(Errors(r), Is.EqualTo(new[]
            {
                "sticks[1].b: unknown particle id \"n3\"",
                "sticks[2].a: unknown particle id \"n01\"",
                "sticks[3].a: unknown particle id \"n\"",
                "sticks[4].a: unknown particle id \"x1\"",
                "sticks[5].a: unknown particle id \"1\"",
            }));
        }

        [Test]
        public void AnIdOffThePatternStillFindsTheEarlierIdsAndDuplicates()
        {
            var r = Read("\"n0\" \"n1\" \"x\" \"n3\" \"n1\" \"x\"", string.Join(", ", Stick("\"n0\"", "\"n1\""), Stick("\"x\"", "\"n3\""), Stick("\"n4\"", "\"n0\"")));
            Assert.That(Errors(r), Is.EqualTo(new[]
            {
                "particles[4].id: duplicate particle id \"n1\" (first at particles[1])",
                "particles[5].id: duplicate particle id \"x\" (first at particles[2])",
                "sticks[2].a: unknown particle id \"n4\"",
            }));
        }

        [Test]
        public void AParticleWithoutAnIdLeavesItsIdUnknown()
        {
            var r = Read("\"n0\" - \"n2\"", string.Join(", ", Stick("\"n0\"", "\"n2\""), Stick("\"n1\"", "\"n2\"")));
            Assert.That(Errors(r), Is.EqualTo(new[]
            {
                "particles[1]: a particle must be an object",
                "sticks[1].a: unknown particle id \"n1\"",
            }));
        }

        [Test]
        public void IntegerIdsAreTheirDecimalText()
        {
            var r = Read("0 1 2", string.Join(", ", Stick("0", "\"2\""), Stick("1", "2")));
            Assert.That(Errors(r), Is.Empty);
            Assert.That(r.Config.Sticks.Select(s => (s.A, s.B)), Is.EqualTo(new[] { (0, 2), (1, 2) }));
            Assert.That(r.Config.ParticleIds, Is.EqualTo(new[] { "0", "1", "2" }));
        }

        [Test]
        public void AFirstIdNotEndingInZeroUsesTheDictionary()
        {
            var r = Read("\"n1\" \"n2\" \"n1\"", Stick("\"n2\"", "\"n1\""));
            Assert.That(Errors(r), Is.EqualTo(new[] { "particles[2].id: duplicate particle id \"n1\" (first at particles[0])" }));
        }
    }
}
