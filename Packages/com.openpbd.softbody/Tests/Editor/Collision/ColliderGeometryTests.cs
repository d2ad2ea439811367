using NUnit.Framework;
using OpenPbd.Collision;
using Unity.Mathematics;

namespace OpenPbd.Editor.Tests.Collision
{
    /// <summary>Signed distances agree with brute-force sampling of each surface; raycasts find the entry point.</summary>
    public class ColliderGeometryTests
    {
        static readonly quaternion Tilt = quaternion.Euler(new float3(0.4f, -0.9f, 0.25f));

        /// <summary>A dense sample of the shape's surface in world space (local samples rotated and moved).</summary>
        static float3[] Surface(ColliderShape s, int n)
        {
            var points = new System.Collections.Generic.List<float3>();
            for (int i = 0; i < n; i++)
                for (int j = 0; j < n; j++)
                {
                    float u = (i + 0.5f) / n, v = (j + 0.5f) / n;
                    switch (s.Type)
                    {
                        case ColliderType.Sphere:
                        {
                            float theta = math.acos(1f - 2f * u), phi = 2f * math.PI * v;
                            points.Add(s.Radius * new float3(math.sin(theta) * math.cos(phi), math.cos(theta), math.sin(theta) * math.sin(phi)));
                            break;
                        }
                        case ColliderType.Box:
                            for (int axis = 0; axis < 3; axis++)
                                for (int side = -1; side <= 1; side += 2)
                                {
                                    var p = new float3();
                                    p[axis] = side * s.HalfExtents[axis];
                                    p[(axis + 1) % 3] = (2f * u - 1f) * s.HalfExtents[(axis + 1) % 3];
                                    p[(axis + 2) % 3] = (2f * v - 1f) * s.HalfExtents[(axis + 2) % 3];
                                    points.Add(p);
                                }
                            break;
                        case ColliderType.Capsule:
                        {
                            float theta = math.acos(1f - 2f * u), phi = 2f * math.PI * v;
                            var dir = new float3(math.sin(theta) * math.cos(phi), math.cos(theta), math.sin(theta) * math.sin(phi));
                            float y = math.clamp(dir.y * 4f, -1f, 1f) * s.HalfHeight; // caps and the side
                            points.Add(new float3(0f, y, 0f) + s.Radius * (math.abs(y) < s.HalfHeight ? math.normalize(new float3(dir.x, 0f, dir.z)) : dir));
                            break;
                        }
                    }
                }
            var world = points.ToArray();
            for (int i = 0; i < world.Length; i++) world[i] = s.Position + math.rotate(s.Rotation, world[i]);
            return world;
        }

        static void AgreesWithSampling(ColliderShape s, int samples, float tolerance)
        {
            var surface = Surface(s, samples);
            var random = new System.Random(7);
            float R() => (float)(random.NextDouble() * 4.0 - 2.0);
            for (int q = 0; q < 200; q++)
            {
                float3 p = s.Position + new float3(R(), R(), R());
                float d = ColliderGeometry.SignedDistance(s, p, out float3 n);
                float nearest = float.PositiveInfinity;
                foreach (var x in surface) nearest = math.min(nearest, math.distance(p, x));
                Assert.That(math.abs(d), Is.EqualTo(nearest).Within(tolerance), $"query {p}");
                Assert.That(math.length(n), Is.EqualTo(1f).Within(1e-4f));
                float dStep = ColliderGeometry.SignedDistance(s, p + 1e-3f * n, out _);
                Assert.That(dStep, Is.GreaterThan(d), "the normal points outward");
            }
        }

        [Test] public void SphereDistanceMatchesSampling() => AgreesWithSampling(ColliderShape.Sphere(new float3(0.3f, -0.2f, 1f), 0.7f), 120, 0.03f);

        [Test] public void BoxDistanceMatchesSampling() => AgreesWithSampling(ColliderShape.Box(new float3(1f, 0f, -0.5f), new float3(0.6f, 0.3f, 0.9f), Tilt), 60, 0.03f);

        [Test]
        public void CapsuleDistanceMatchesSampling()
        {
            var capsule = ColliderShape.Capsule(new float3(-0.5f, 0f, 0.2f), new float3(0.6f, 0.8f, -0.3f), 0.35f);
            AgreesWithSampling(capsule, 150, 0.03f);
        }

        [Test]
        public void PlaneDistanceIsHeightAlongTheNormal()
        {
            var plane = ColliderShape.Plane(new float3(0f, 1f, 0f), new float3(0f, 0f, 1f));
            Assert.That(ColliderGeometry.SignedDistance(plane, new float3(5f, 7f, 3f), out float3 n), Is.EqualTo(3f).Within(1e-5f));
            Assert.That(n.z, Is.EqualTo(1f).Within(1e-5f));
        }

        [Test]
        public void RaycastFindsTheInflatedEntry()
        {
            var box = ColliderShape.Box(float3.zero, new float3(1f, 1f, 1f), quaternion.identity);
            Assert.That(ColliderGeometry.Raycast(box, new float3(-5f, 0f, 0f), new float3(5f, 0f, 0f), 0.5f, 1e-4f, out float t, out float3 n), Is.True);
            Assert.That(t, Is.EqualTo(0.35f).Within(1e-5f), "enters at x = -1.5");
            Assert.That(n.x, Is.EqualTo(-1f));
            var sphere = ColliderShape.Sphere(float3.zero, 1f);
            Assert.That(ColliderGeometry.Raycast(sphere, new float3(0f, 3f, 0f), new float3(0f, -3f, 0f), 0f, 1e-4f, out t, out n), Is.True);
            Assert.That(t, Is.EqualTo(1f / 3f).Within(1e-5f));
            Assert.That(ColliderGeometry.Raycast(sphere, new float3(0f, 3f, 0f), new float3(0f, 5f, 0f), 0f, 1e-4f, out _, out _), Is.False, "moving away");
            Assert.That(ColliderGeometry.Raycast(sphere, float3.zero, new float3(0f, 5f, 0f), 0f, 1e-4f, out _, out _), Is.False, "starting inside");
        }
    }
}
