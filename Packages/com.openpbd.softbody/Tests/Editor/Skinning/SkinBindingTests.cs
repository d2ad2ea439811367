using System;
using System.Collections.Generic;
using NUnit.Framework;
using OpenPbd.Skinning;
using Unity.Mathematics;

namespace OpenPbd.Editor.Tests.Skinning
{
    /// <summary>KNN skin weights: the true nearest particles (against brute force), and weights that are a partition of unity.</summary>
    public class SkinBindingTests
    {
        static List<float3> RandomPoints(Random random, int n, float3 size)
        {
            var points = new List<float3>();
            for (int i = 0; i < n; i++)
                points.Add(new float3((float)random.NextDouble(), (float)random.NextDouble(), (float)random.NextDouble()) * size);
            return points;
        }

        [Test]
        public void WeightsArePartitionsOfUnityOverTheNearestParticles()
        {
            var random = new Random(11);
            // Clustered and flat particle sets stress the grid: a slab 10 x 0.1 x 3 and points far outside it.
            var particles = RandomPoints(random, 500, new float3(10f, 0.1f, 3f));
            var vertices = RandomPoints(random, 3000, new float3(14f, 2f, 5f));
            for (int i = 0; i < vertices.Count; i++) vertices[i] -= new float3(2f, 1f, 1f);
            SkinInfluence[] influences = SkinBinding.Bind(vertices, particles);
            for (int v = 0; v < vertices.Count; v++)
            {
                SkinInfluence s = influences[v];
                Assert.That(math.csum(s.Weights), Is.EqualTo(1f).Within(1e-5f));
                Assert.That(math.all(s.Weights >= 0f));
                Assert.That(s.Weights.x >= s.Weights.y && s.Weights.y >= s.Weights.z && s.Weights.z >= s.Weights.w, "sorted, as Unity expects");
                // The four handles are the four nearest particles (brute force), in order.
                var order = new List<int>();
                for (int p = 0; p < particles.Count; p++) order.Add(p);
                order.Sort((a, b) => math.distancesq(vertices[v], particles[a]).CompareTo(math.distancesq(vertices[v], particles[b])));
                for (int k = 0; k < 4; k++)
                    Assert.That(math.distance(vertices[v], particles[s.Handles[k]]), Is.EqualTo(math.distance(vertices[v], particles[order[k]])).Within(1e-5f));
            }
        }

        [Test]
        public void VertexOnAParticleFollowsIt()
        {
            var random = new Random(12);
            var particles = RandomPoints(random, 200, new float3(1f));
            var vertices = new List<float3> { particles[17], particles[150] };
            SkinInfluence[] influences = SkinBinding.Bind(vertices, particles);
            Assert.That(influences[0].Handles.x, Is.EqualTo(17));
            Assert.That(influences[0].Weights.x, Is.GreaterThan(0.9999f));
            Assert.That(influences[1].Handles.x, Is.EqualTo(150));
            Assert.That(influences[1].Weights.x, Is.GreaterThan(0.9999f));
        }

        [Test]
        public void WeightsFallToZeroAtTheNextNeighbour()
        {
            // Particles on a line at 0, 1, 2, 3, 4; with k = 1 a vertex at 0.5 + d weighs 1/d0^2 - 1/d1^2 > 0 for its nearest.
            var particles = new List<float3>();
            for (int i = 0; i < 5; i++) particles.Add(new float3(i, 0f, 0f));
            SkinInfluence[] two = SkinBinding.Bind(new List<float3> { new float3(1.25f, 0f, 0f) }, particles, 2);
            // d = 0.25, 0.75 and the cutoff at d_3 = 1.25: w = 16 - 0.64, 1.778 - 0.64.
            float w0 = 16f - 0.64f, w1 = 1f / 0.5625f - 0.64f;
            Assert.That(two[0].Handles.xy, Is.EqualTo(new int2(1, 2)));
            Assert.That(two[0].Weights.x, Is.EqualTo(w0 / (w0 + w1)).Within(1e-5f));
            Assert.That(two[0].Weights.y, Is.EqualTo(w1 / (w0 + w1)).Within(1e-5f));
            Assert.That(two[0].Weights.zw, Is.EqualTo(float2.zero));
        }

        [Test]
        public void FewerParticlesThanInfluencesUsesAll()
        {
            var particles = new List<float3> { new float3(0f), new float3(1f, 0f, 0f) };
            SkinInfluence[] s = SkinBinding.Bind(new List<float3> { new float3(0.25f, 0f, 0f) }, particles);
            Assert.That(s[0].Weights.x, Is.EqualTo(16f / (16f + 1f / 0.5625f)).Within(1e-5f), "pure inverse square without a cutoff");
            Assert.That(s[0].Weights.zw, Is.EqualTo(float2.zero));
        }

        [Test]
        public void BadInputNamesTheOffendingValue()
        {
            var particles = new List<float3> { new float3(0f) };
            Assert.That(() => SkinBinding.Bind(new List<float3> { new float3(float.NaN) }, particles), Throws.ArgumentException.With.Message.Contains("vertices[0]"));
            Assert.That(() => SkinBinding.Bind(new List<float3>(), new List<float3>()), Throws.ArgumentException.With.Message.Contains("particle"));
            Assert.That(() => SkinBinding.Bind(new List<float3>(), particles, 5), Throws.ArgumentException.With.Message.Contains("got 5"));
            Assert.That(() => SkinBinding.Bind(new List<float3>(), new List<float3> { new float3(float.PositiveInfinity, 0f, 0f) }), Throws.ArgumentException.With.Message.Contains("particles[0]"));
        }
    }
}
