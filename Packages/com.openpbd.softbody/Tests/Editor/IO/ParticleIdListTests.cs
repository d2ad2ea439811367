using System;
using System.Collections.Generic;
using System.Linq;
using NUnit.Framework;
using OpenPbd.IO;

namespace OpenPbd.Editor.Tests.IO
{
    /// <summary>
    /// <see cref="ParticleIdList"/> answers as a <see cref="List{T}"/> of the same ids, numbered or not, through every
    /// change; it holds numbered ids without strings and stops doing so at the first id off the pattern.
    /// </summary>
    public class ParticleIdListTests
    {
        /// <summary>The next id to add: mostly the numbered one, sometimes one that breaks the pattern in one of its ways.</summary>
        static string NextId(Random random, string prefix, int count)
        {
            switch (random.Next(40))
            {
                case 0: return null;
                case 1: return "";
                case 2: return prefix + "0" + count;                  // a leading zero
                case 3: return prefix + (count + 1);                   // skips one
                case 4: return count > 0 ? prefix + (count - 1) : "x"; // a duplicate of the last
                case 5: return "x" + prefix + count;                   // another prefix
                case 6: return prefix + count + "a";
                default: return prefix + count;
            }
        }

        static readonly string[] Prefixes = { "p", "", "node_", "0", "p1" };

        [Test]
        public void AnswersAsAListOfTheSameIdsThroughRandomChanges([ValueSource(nameof(Prefixes))] string prefix)
        {
            for (int seed = 0; seed < 200; seed++)
            {
                var random = new Random(seed);
                var list = new ParticleIdList();
                var model = new List<string>();
                int steps = random.Next(1, 60);
                for (int step = 0; step < steps; step++)
                {
                    int op = random.Next(24);
                    if (op == 0 && model.Count > 0)
                    {
                        int i = random.Next(model.Count);
                        string value = random.Next(2) == 0 ? prefix + i : NextId(random, prefix, i);
                        list[i] = value;
                        model[i] = value;
                    }
                    else if (op == 2)
                    {
                        int i = random.Next(model.Count + 1);
                        string value = random.Next(2) == 0 ? prefix + model.Count : NextId(random, prefix, i);
                        list.Insert(i, value);
                        model.Insert(i, value);
                    }
                    else if (op == 3 && model.Count > 0)
                    {
                        int i = random.Next(2) == 0 ? model.Count - 1 : random.Next(model.Count);
                        list.RemoveAt(i);
                        model.RemoveAt(i);
                    }
                    else if (op == 4)
                    {
                        string value = random.Next(2) == 0 ? prefix + random.Next(model.Count + 2) : "x";
                        Assert.That(list.Remove(value), Is.EqualTo(model.Remove(value)));
                    }
                    else if (op == 1 && random.Next(10) == 0)
                    {
                        list.Clear();
                        model.Clear();
                    }
                    else
                    {
                        string id = NextId(random, prefix, model.Count);
                        list.Add(id);
                        model.Add(id);
                    }
                    string where = $"seed {seed}, step {step}";
                    Assert.That(list.Count, Is.EqualTo(model.Count), where);
                    Assert.That(list.ToArray(), Is.EqualTo(model.ToArray()), where);
                    var copy = new string[model.Count + 1];
                    list.CopyTo(copy, 1);
                    Assert.That(copy.Skip(1).ToArray(), Is.EqualTo(model.ToArray()), where);
                    for (int i = 0; i < model.Count; i++) Assert.That(list[i], Is.EqualTo(model[i]), where);
                    foreach (var probe in model.Concat(new[] { prefix + model.Count, prefix + "01", null, "", "x" }))
                    {
                        Assert.That(list.IndexOf(probe), Is.EqualTo(model.IndexOf(probe)), $"{where}: IndexOf({probe ?? "null"})");
                        Assert.That(list.Contains(probe), Is.EqualTo(model.Contains(probe)), where);
                    }
                }
            }
        }

        [Test]
        public void NumberedIdsStayNumberedUntilTheFirstIdOffThePattern()
        {
            var list = new ParticleIdList();
            Assert.That(list.IsNumbered, Is.True, "empty");
            for (int i = 0; i < 1000; i++) list.Add("n" + i);
            Assert.That(list.IsNumbered, Is.True);
            list[500] = "n500";
            Assert.That(list.IsNumbered, Is.True, "setting an id to what it is");
            list.Add("n1000");
            Assert.That(list.IsNumbered, Is.True, "the next id");
            list.RemoveAt(1000);
            Assert.That(list.IsNumbered, Is.True, "the last id removed");
            list.Add("n999");
            Assert.That(list.IsNumbered, Is.False, "a duplicate");
            Assert.That(list[999], Is.EqualTo("n999"));
            Assert.That(list[1000], Is.EqualTo("n999"));
            Assert.That(list.IndexOf("n999"), Is.EqualTo(999), "the first of the two");
        }

        [Test]
        public void ChangingTheListWhileEnumeratingItThrowsAsAListDoes()
        {
            foreach (var change in new System.Action<ParticleIdList>[] { l => l.Add("p3"), l => l.Add("x"), l => l.Clear(), l => l[0] = "p0", l => l.RemoveAt(2), l => l.Insert(0, "y") })
            {
                var list = new ParticleIdList { "p0", "p1", "p2" };
                Assert.Throws<InvalidOperationException>(() => { foreach (var id in list) change(list); });
                var strings = new ParticleIdList { "a", "b", "c" };
                Assert.Throws<InvalidOperationException>(() => { foreach (var id in strings) change(strings); });
            }
        }

        [Test]
        public void AFirstIdNotEndingInZeroIsNotNumbered()
        {
            var list = new ParticleIdList();
            list.Add("n1");
            Assert.That(list.IsNumbered, Is.False);
            Assert.That(list.ToArray(), Is.EqualTo(new[] { "n1" }));
        }

        [Test]
        public void AnIndexOutsideTheListThrowsAsAListDoes()
        {
            var list = new ParticleIdList();
            list.Add("p0");
            Assert.Throws<ArgumentOutOfRangeException>(() => { var _ = list[1]; });
            Assert.Throws<ArgumentOutOfRangeException>(() => { var _ = list[-1]; });
            Assert.Throws<ArgumentOutOfRangeException>(() => list[1] = "p1");
            Assert.That(list.IsNumbered, Is.True, "a failed set changes nothing");
        }

        [Test]
        public void ANumberedFileIsReadWithoutIdStrings()
        {
            var particles = string.Join(", ", Enumerable.Range(0, 100).Select(i => $"{{\"id\": \"p{i}\", \"position\": [{i}, 0, 0]}}"));
            var sticks = string.Join(", ", Enumerable.Range(0, 99).Select(i => $"{{\"a\": \"p{i}\", \"b\": \"p{i + 1}\"}}"));
            var r = ParticleConfigReader.Read("{\"format\": \"openpbd-softbody\", \"version\": 1, \"particles\": [" + particles + "], \"sticks\": [" + sticks + "]}", "n.json");
            Assert.That(r.Errors, Is.Empty);
            Assert.That(r.Config.ParticleIds.IsNumbered, Is.True);
            Assert.That(r.Config.ParticleIds[42], Is.EqualTo("p42"));
            Assert.That(r.Config.Sticks[41].A, Is.EqualTo(41));
        }
    }
}
