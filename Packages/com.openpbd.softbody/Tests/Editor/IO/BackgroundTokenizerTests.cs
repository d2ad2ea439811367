using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;
using System.Linq;
using System.Text;
using System.Threading;
using NUnit.Framework;
using OpenPbd.IO;

namespace OpenPbd.Editor.Tests.IO
{
    /// <summary>
    /// Tokenizing on a second thread (<see cref="ParticleConfigReader.BackgroundTokenizerBytes"/>) changes nothing but the
    /// thread: the same configuration and the same messages, at the same lines and columns, for good, broken and cut
    /// texts, across the chunks the tokens travel in; progress comes on the calling thread; a read stopped by an exception
    /// stops the tokenizer and closes the file.
    /// </summary>
    public class BackgroundTokenizerTests
    {
        long m_Threshold;

        [SetUp]
        public void KeepThreshold() => m_Threshold = ParticleConfigReader.BackgroundTokenizerBytes;

        [TearDown]
        public void RestoreThreshold() => ParticleConfigReader.BackgroundTokenizerBytes = m_Threshold;

        /// <summary>A grid body of width*width particles: about 14 tokens a particle and 6 a stick, so width 40 crosses chunks of thousands of tokens.</summary>
        static string Grid(int width)
        {
            var ci = CultureInfo.InvariantCulture;
            var sb = new StringBuilder("{\"format\": \"openpbd-softbody\", \"version\": 1,\n\"defaults\": {\"compliance\": 0.001},\n\"particles\": [\n");
            for (int i = 0; i < width * width; i++)
                sb.Append(i == 0 ? "" : ",\n").Append("{\"id\": \"n").Append(i.ToString(ci)).Append("\", \"position\": [")
                  .Append((0.1 * (i % width)).ToString(ci)).Append(", 0, ").Append((0.1 * (i / width)).ToString(ci)).Append(i == 0 ? "], \"fixed\": true}" : "]}");
            sb.Append("],\n\"sticks\": [\n");
            bool first = true;
            for (int i = 0; i < width * width; i++)
            {
                if ((i + 1) % width != 0) { sb.Append(first ? "" : ",\n").Append("{\"a\": \"n").Append(i.ToString(ci)).Append("\", \"b\": \"n").Append((i + 1).ToString(ci)).Append("\"}"); first = false; }
                if (i + width < width * width) { sb.Append(",\n{\"a\": \"n").Append(i.ToString(ci)).Append("\", \"b\": \"n").Append((i + width).ToString(ci)).Append("\", \"damping\": 0.5}"); }
            }
            return sb.Append("]\n}\n").ToString();
        }

        static IEnumerable<string> Texts()
        {
            string small = Grid(3), large = Grid(40);
            yield return small;
            yield return large;
            yield return "";
            yield return "   \n  ";
            yield return "// only a comment\n";
            yield return "[1, 2]";
            yield return small + " {}";
            yield return small.Replace("\"version\": 1", "\"version\": undefined");
            yield return small.Replace("\"version\": 1", "\"version\": new Date(1)");
            yield return small.Replace("0.1, 0, 0", "1e400, 0, 0");
            yield return small.Replace("\"fixed\": true", "\"fixed\": true, \"mass\": 123456789012345678901234567890");
            yield return small.Replace("\"particles\"", "/* block */ \"particles\"");
            yield return new string('[', 100) + new string(']', 100);
            yield return large.Replace("\"n1500\"", "\"n1500"); // unterminated string late in the text
            yield return large.Replace("\"b\": \"n1599\"", "\"b\": \"n1599\", \"kind\": sideways");
            foreach (int cut in new[] { 1, 10, 57, 200, small.Length - 3, small.Length / 2 }) yield return small.Substring(0, cut);
            for (int k = 1; k <= 12; k++) yield return large.Substring(0, large.Length * k / 13); // cut inside every part of the text
            foreach (var t in AtChunkBoundaries(large)) yield return t;
            var random = new Random(7);
            for (int m = 0; m < 150; m++)
            {
                var chars = (m % 5 == 0 ? large : small).ToCharArray().ToList();
                int edits = 1 + random.Next(4);
                for (int e = 0; e < edits; e++)
                {
                    int at = random.Next(chars.Count);
                    switch (random.Next(3))
                    {
                        case 0: chars.RemoveAt(at); break;
                        case 1: chars.Insert(at, "{}[],:\"0-e.ntfu/ \n"[random.Next(18)]); break;
                        default: chars[at] = "{}[],:\"0123456789-e.ntfu"[random.Next(24)]; break;
                    }
                }
                yield return new string(chars.ToArray());
            }
        }

        /// <summary>
        /// The large text (on one line) cut, broken or given a comment right after token k, for k around every multiple of the
        /// chunks' sizes (1024 tokens when the caller tokenizes, 16 384 on the second thread): the end, an error and a
        /// run of comments each fall on a chunk's last token, its first, and beside them.
        /// </summary>
        static IEnumerable<string> AtChunkBoundaries(string text)
        {
            text = text.Replace('\n', ' ');
            var ends = new List<int>(); // the column after each token (one line: the offset)
            using (var reader = new Newtonsoft.Json.JsonTextReader(new StringReader(text)))
                while (reader.Read()) ends.Add(reader.LinePosition);
            Assert.That(ends.Count, Is.GreaterThan(2 * 16384 + 2), "fixture: the text spans three pipe chunks");
            foreach (int m in new[] { 1024, 2048, 3072, 16384, 2 * 16384 })
                for (int k = m - 1; k <= m + 1; k++)
                {
                    int at = ends[k - 1]; // after token k (counting from 1)
                    yield return text.Substring(0, at);
                    yield return text.Substring(0, at) + "#" + text.Substring(at);
                    yield return text.Substring(0, at) + " /* a */ // b\n /* c */ " + text.Substring(at);
                }
        }

        static string Describe(ConfigReadResult r)
        {
            var sb = new StringBuilder();
            foreach (var m in r.Errors) sb.Append("E ").Append(m).Append('\n');
            foreach (var m in r.Warnings) sb.Append("W ").Append(m).Append('\n');
            if (r.Config == null) return sb.Append("no config").ToString();
            var c = r.Config;
            sb.Append(string.Join(",", c.ParticleIds)).Append('\n');
            foreach (var p in c.Particles) sb.Append(p.Position).Append(p.Mass.ToString("R", CultureInfo.InvariantCulture)).Append(';');
            foreach (var s in c.Sticks) sb.Append(s.A).Append('-').Append(s.B).Append(' ').Append(s.RestLength.ToString("R", CultureInfo.InvariantCulture)).Append(s.Damping).Append(s.Compliance).Append(';');
            foreach (var p in c.Pins) sb.Append(p.Particle).Append(';');
            return sb.ToString();
        }

        [Test]
        public void AnyTextReadsTheSameWithTheTokenizerOnASecondThread()
        {
            int index = 0, failed = 0;
            foreach (string text in Texts())
            {
                ParticleConfigReader.BackgroundTokenizerBytes = long.MaxValue;
                string alone = Describe(ParticleConfigReader.Read(text, "t.json"));
                ParticleConfigReader.BackgroundTokenizerBytes = 0;
                string background = Describe(ParticleConfigReader.Read(text, "t.json"));
                Assert.That(background, Is.EqualTo(alone), $"text {index} ({text.Length} characters)");
                if (alone.StartsWith("E ", StringComparison.Ordinal)) failed++;
                index++;
            }
            Assert.That(failed, Is.GreaterThan(index / 2), "fixture: most texts are broken");
        }

        /// <summary>A text reader that notes the threads that read it.</summary>
        sealed class ThreadNotingReader : StringReader
        {
            public readonly HashSet<int> Threads = new HashSet<int>();
            public ThreadNotingReader(string s) : base(s) { }

            public override int Read(char[] buffer, int index, int count)
            {
                lock (Threads) Threads.Add(Thread.CurrentThread.ManagedThreadId);
                return base.Read(buffer, index, count);
            }
        }

        [Test]
        public void FromTheThresholdOnASecondThreadReadsTheText()
        {
            string text = Grid(10);
            int me = Thread.CurrentThread.ManagedThreadId;
            ParticleConfigReader.BackgroundTokenizerBytes = text.Length;
            var below = new ThreadNotingReader(text);
            Assert.That(ParticleConfigReader.Read(below, "b.json", text.Length - 1).Succeeded, Is.True);
            Assert.That(below.Threads, Is.EqualTo(new[] { me }), "below the threshold: this thread");
            var at = new ThreadNotingReader(text);
            Assert.That(ParticleConfigReader.Read(at, "a.json", text.Length).Succeeded, Is.True);
            Assert.That(at.Threads.Count, Is.EqualTo(1));
            Assert.That(at.Threads.Contains(me), Is.False, "at the threshold: another thread");
        }

        [Test]
        public void ProgressComesOnTheCallingThreadRisingAndEndsOnce([Values(0L, long.MaxValue)] long threshold)
        {
            string path = Path.Combine(Path.GetTempPath(), $"openpbd-bg-{Guid.NewGuid():N}.json");
            File.WriteAllText(path, Grid(300)); // about 6 MB
            try
            {
                ParticleConfigReader.BackgroundTokenizerBytes = threshold;
                int me = Thread.CurrentThread.ManagedThreadId;
                var threads = new HashSet<int>();
                var calls = new List<long>();
                long size = new FileInfo(path).Length;
                var r = ParticleConfigReader.ReadFile(path, (read, total) =>
                {
                    threads.Add(Thread.CurrentThread.ManagedThreadId);
                    calls.Add(read);
                    Assert.That(total, Is.EqualTo(size));
                });
                Assert.That(r.Succeeded, Is.True, string.Join("\n", r.Errors));
                Assert.That(threads, Is.EqualTo(new[] { me }));
                Assert.That(calls.Count, Is.GreaterThanOrEqualTo(3), "several megabytes");
                Assert.That(calls.Count, Is.LessThanOrEqualTo(size / (1 << 20) + 2), "at most once per megabyte, and at the end");
                for (int i = 1; i < calls.Count; i++) Assert.That(calls[i], Is.GreaterThan(calls[i - 1]), "rising, the end once");
                Assert.That(calls[calls.Count - 1], Is.EqualTo(size));
            }
            finally { File.Delete(path); }
        }

        /// <summary>A text reader that fails with an IOException after <see cref="FailAfter"/> characters, noting reads after it was closed.</summary>
        sealed class FailingReader : StringReader
        {
            public int FailAfter = int.MaxValue, Given, ReadsAfterClose;
            public bool Closed;
            public FailingReader(string s) : base(s) { }

            public override int Read(char[] buffer, int index, int count)
            {
                if (Closed) ReadsAfterClose++;
                if (Given >= FailAfter) throw new IOException("the disk went away");
                int n = base.Read(buffer, index, Math.Min(count, Math.Max(1, FailAfter - Given)));
                Given += n;
                return n;
            }

            protected override void Dispose(bool disposing)
            {
                Closed = true;
                base.Dispose(disposing);
            }
        }

        [Test]
        public void AFailingTextReaderFailsTheReadAndIsClosedEitherWay([Values(0L, long.MaxValue)] long threshold)
        {
            string text = Grid(40);
            ParticleConfigReader.BackgroundTokenizerBytes = threshold;
            foreach (int failAfter in new[] { 0, 1, 5000, text.Length / 2, text.Length - 1 })
            {
                var reader = new FailingReader(text) { FailAfter = failAfter };
                var e = Assert.Throws<IOException>(() => ParticleConfigReader.Read(reader, "f.json", text.Length));
                Assert.That(e.Message, Is.EqualTo("the disk went away"));
                Assert.That(reader.Closed, Is.True, $"closed (fail after {failAfter})");
                Assert.That(reader.ReadsAfterClose, Is.EqualTo(0), "the tokenizer stopped before the text was closed");
            }
        }

        [Test]
        public void AnExceptionThatStopsTheReadStopsTheTokenizerAndClosesTheFile()
        {
            string path = Path.Combine(Path.GetTempPath(), $"openpbd-bg-{Guid.NewGuid():N}.json");
            File.WriteAllText(path, Grid(300));
            try
            {
                ParticleConfigReader.BackgroundTokenizerBytes = 0;
                var e = Assert.Throws<InvalidOperationException>(() => ParticleConfigReader.ReadFile(path, (read, total) => throw new InvalidOperationException("stop")));
                Assert.That(e.Message, Is.EqualTo("stop"));
                using (var exclusive = new FileStream(path, FileMode.Open, FileAccess.ReadWrite, FileShare.None))
                    Assert.That(exclusive.Length, Is.GreaterThan(1 << 20), "the reader closed the file");
            }
            finally { File.Delete(path); }
        }
    }
}
