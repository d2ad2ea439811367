using System.Collections.Generic;
using System.Linq;
using NUnit.Framework;
using OpenPbd.Dynamics;
using Unity.Mathematics;

namespace OpenPbd.Cli.Tests
{
    /// <summary>The locality bench's three memory orders are the same cloth, and only the sorted one is local.</summary>
    public class LocalityBenchTests
    {
        /// <summary>Each stick as its two end positions (lower first) and rest length: the cloth's graph whatever the ids.</summary>
        static List<string> Graph(VerletParticleSystem s)
        {
            var edges = new List<string>();
            for (int k = 0; k < s.StickCount; k++)
            {
                float3 a = s.Positions[s.Sticks[k].A], b = s.Positions[s.Sticks[k].B];
                if (a.x > b.x || a.x == b.x && a.z > b.z) (a, b) = (b, a);
                edges.Add($"{a.x:R},{a.y:R},{a.z:R}-{b.x:R},{b.y:R},{b.z:R}:{s.Sticks[k].RestLength:R}");
            }
            edges.Sort(System.StringComparer.Ordinal);
            return edges;
        }

        /// <summary>Mean distance (m) between particles next to each other in memory.</summary>
        static double Neighbour(VerletParticleSystem s)
        {
            double sum = 0;
            for (int i = 1; i < s.ParticleCount; i++) sum += math.distance(s.Positions[i - 1], s.Positions[i]);
            return sum / (s.ParticleCount - 1);
        }

        [Test]
        public void ThreeOrdersOfOneClothOnlyTheSortedOneLocal()
        {
            using var natural = LocalityBench.Build(32, 0);
            using var shuffled = LocalityBench.Build(32, 1);
            using var sorted = LocalityBench.Build(32, 2);
            var graph = Graph(natural);
            Assert.That(Graph(shuffled), Is.EqualTo(graph), "shuffling renames particles and reorders sticks, nothing else");
            Assert.That(Graph(sorted), Is.EqualTo(graph));
            foreach (var s in new[] { shuffled, sorted })
            {
                Assert.That(s.Pins.Length, Is.EqualTo(32));
                for (int p = 0; p < s.Pins.Length; p++) Assert.That(s.Positions[s.Pins[p].Particle].z, Is.EqualTo(0f), "the first row stays pinned");
            }
            double spacing = 0.0101;
            Assert.That(Neighbour(natural), Is.LessThan(2 * spacing), "row-major: neighbours in memory are neighbours in the cloth");
            Assert.That(Neighbour(shuffled), Is.GreaterThan(10 * spacing), "shuffled: a random pair, about a third of the 0.32 m side apart");
            Assert.That(Neighbour(sorted), Is.LessThan(4 * spacing), "Morton order brings them back together (its Z jumps included)");
            var order = Enumerable.Range(0, sorted.StickCount).Select(k => math.min(sorted.Sticks[k].A, sorted.Sticks[k].B)).ToList();
            Assert.That(order, Is.Ordered, "sticks by their lower particle");
        }
    }
}
