using System.Collections.Generic;
using System.Linq;
using NUnit.Framework;
using OpenPbd.IO;
using OpenPbd.JBeam;

namespace OpenPbd.Editor.Tests.JBeam
{
    /// <summary>BeamNG's reader rules, one snippet each.</summary>
    public class JBeamParserTests
    {
        static JBeamValue Parse(string text, out List<ConfigMessage> warnings, out List<ConfigMessage> errors)
        {
            warnings = new List<ConfigMessage>();
            errors = new List<ConfigMessage>();
            return JBeamParser.Parse(text, "t.jbeam", warnings, errors);
        }

        static JBeamValue Clean(string text)
        {
            var root = Parse(text, out var warnings, out var errors);
            Assert.That(errors.Select(e => e.ToString()), Is.Empty);
            Assert.That(warnings.Select(w => w.ToString()), Is.Empty);
            return root;
        }

        [TestCase("{\"a\": [1, 2, 3,]}")]
        [TestCase("{\"a\": [1 2 3]}")]
        [TestCase("{\"a\": [1,, 2,,, 3]}")]
        [TestCase("{\"a\": [,1, 2, 3]}")]
        [TestCase("{,\"a\":, [1 2 3],}")]
        [TestCase("{\"a\" = [1 2 3]}")]
        [TestCase("{a: [1 2 3]}")]
        [TestCase("\"a\": [1 2 3]")]
        [TestCase("{\r\n\t\"a\":\t[1\r\n2\t3]\r\n}")]
        [TestCase("\uFEFF{\"a\": [1 2 3]}")]
        [TestCase("{\"a\": [1 /* two */ 2 // three\n 3]}")]
        [TestCase("{\"a\": [1 2 3]} // end comment without newline")]
        public void CommasAreWhitespaceAndKeysMayBeBareOrUseEquals(string text)
        {
            var root = Clean(text);
            var a = root["a"];
            Assert.That(a.Items.Select(i => i.Number), Is.EqualTo(new[] { 1.0, 2.0, 3.0 }));
        }

        [Test]
        public void NumbersAcceptExponentsLeadingZerosAndTrailingDots()
        {
            var root = Clean("{\"n\": [1e-3, 2.5E2, 00.50, 1., -4, +7]}");
            Assert.That(root["n"].Items.Select(i => i.Number), Is.EqualTo(new[] { 1e-3, 250, 0.5, 1.0, -4, 7 }));
        }

        [Test]
        public void LeadingDotNumberIsReadWithAWarning()
        {
            var root = Parse("{\"n\": [-.80, .5]}", out var warnings, out var errors);
            Assert.That(errors, Is.Empty);
            Assert.That(root["n"].Items.Select(i => i.Number), Is.EqualTo(new[] { -0.8, 0.5 }));
            Assert.That(warnings.Count, Is.EqualTo(2));
            Assert.That(warnings[0].Column, Is.EqualTo(8));
        }

        [Test]
        public void DuplicateKeyKeepsTheLastValueWithAWarning()
        {
            var root = Parse("{\"a\": 1,\n \"a\": 2}", out var warnings, out _);
            Assert.That(root["a"].Number, Is.EqualTo(2));
            Assert.That(root.Members.Count, Is.EqualTo(1));
            Assert.That(warnings.Single().Line, Is.EqualTo(2));
        }

        [Test]
        public void ContentAfterTheRootIsIgnoredWithAWarning()
        {
            var root = Parse("{\"a\": 1}\n{\"b\": 2}", out var warnings, out var errors);
            Assert.That(errors, Is.Empty);
            Assert.That(root["b"], Is.Null);
            Assert.That(warnings.Single().Line, Is.EqualTo(2));
        }

        [Test]
        public void StringsKeepEscapesAndNonAscii()
        {
            var root = Clean("{\"t\": \"quote \\\" backslash \\\\ tab \\t unicode é slash \\/ \\u00e9\"}");
            Assert.That(root["t"].String, Is.EqualTo("quote \" backslash \\ tab \t unicode é slash / é"));
        }

        [Test]
        public void LiteralsAreBoolAndNull()
        {
            var root = Clean("{\"f\": [true, false, null,]}");
            Assert.That(root["f"].Items.Select(i => i.Kind), Is.EqualTo(new[] { JBeamValueKind.Bool, JBeamValueKind.Bool, JBeamValueKind.Null }));
            Assert.That(root["f"].Items[0].Bool, Is.True);
        }

        [Test]
        public void UnclosedBraceIsAnErrorAtTheBrace()
        {
            Parse("{\n  \"part\": {\n    \"nodes\": [\n", out _, out var errors);
            Assert.That(errors.Any(e => e.Message.Contains("unclosed [") && e.Line == 3 && e.Column == 14), Is.True, string.Join("; ", errors));
            Assert.That(errors.Any(e => e.Message.Contains("unclosed {") && e.Line == 2 && e.Column == 11), Is.True, string.Join("; ", errors));
        }

        [Test]
        public void BadTokenIsAnErrorAndParsingGoesOn()
        {
            var root = Parse("{\"a\": @, \"b\": 2}", out _, out var errors);
            Assert.That(errors.Single().Column, Is.EqualTo(7));
            Assert.That(root["b"].Number, Is.EqualTo(2));
        }

        [Test]
        public void ObjectWhereAKeyBelongsIsAnError()
        {
            Parse("{\n \"p\": {\n  {\"x\": 1}\n }\n}", out _, out var errors);
            Assert.That(errors.Single().Message, Does.Contain("expected key"));
            Assert.That(errors.Single().Line, Is.EqualTo(3));
        }

        [Test]
        public void UnclosedStringAndCommentAreErrors()
        {
            Parse("{\"a\": \"never closed}", out _, out var e1);
            Assert.That(e1.Any(e => e.Message == "unclosed string" && e.Column == 7), Is.True);
            Parse("{\"a\": 1 /* never closed", out _, out var e2);
            Assert.That(e2.Any(e => e.Message.Contains("unclosed /*")), Is.True);
        }
    }
}
