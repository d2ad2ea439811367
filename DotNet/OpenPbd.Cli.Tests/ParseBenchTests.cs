using System.Globalization;
using System.Linq;
using System.Text.RegularExpressions;
using NUnit.Framework;

namespace OpenPbd.Cli.Tests
{
    /// <summary>
    /// parse-bench on a generated JSON body: the body read back whole, and the report's rounds (a read and a tokenizer
    /// pass each, at least three) with figures a machine's speed cannot make wrong: counts, and ratios and rates that
    /// are positive and finite.
    /// </summary>
    [NonParallelizable]
    public class ParseBenchTests
    {
        [Test]
        public void AGeneratedBodyIsReadInRoundsBesideTheTokenizer()
        {
            var (code, output, errors) = Cli.Run("parse-bench", "--generate", "400", "--seconds", "0.01");
            Assert.That(code, Is.EqualTo(0), errors);
            // 400 particles on a 20 x 20 grid: 19 x 20 sticks each way.
            Assert.That(output, Does.Contain("400 particles, 760 sticks"));
            var read = Regex.Match(output, @"^read\s+([0-9.]+) MB/s median,\s+([0-9.]+) best of (\d+)", RegexOptions.Multiline);
            var tokens = Regex.Match(output, @"^JsonTextReader\s+([0-9.]+) MB/s median,\s+([0-9.]+) best", RegexOptions.Multiline);
            var ratio = Regex.Match(output, @"^read / tokenizer\s+([0-9.]+) median of the rounds' ratios \(min ([0-9.]+), max ([0-9.]+)\)", RegexOptions.Multiline);
            Assert.That(read.Success && tokens.Success && ratio.Success, Is.True, output);
            Assert.That(int.Parse(read.Groups[3].Value), Is.GreaterThanOrEqualTo(3), "at least three rounds, however short --seconds");
            double Number(Match m, int group) => double.Parse(m.Groups[group].Value, CultureInfo.InvariantCulture);
            foreach (var (m, group) in new[] { (read, 1), (read, 2), (tokens, 1), (tokens, 2), (ratio, 1), (ratio, 2), (ratio, 3) })
                Assert.That(Number(m, group), Is.GreaterThan(0.0).And.LessThan(double.PositiveInfinity), m.Value);
            Assert.That(Number(read, 2), Is.GreaterThanOrEqualTo(Number(read, 1)), "the best is at least the median");
            Assert.That(Number(ratio, 2), Is.LessThanOrEqualTo(Number(ratio, 1)));
            Assert.That(Number(ratio, 1), Is.LessThanOrEqualTo(Number(ratio, 3)));
        }
    }
}
