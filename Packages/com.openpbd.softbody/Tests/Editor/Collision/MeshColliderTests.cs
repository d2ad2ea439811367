using System.Collections.Generic;
using NUnit.Framework;
using OpenPbd.Collision;
using OpenPbd.Dynamics;
using Unity.Mathematics;

namespace OpenPbd.Editor.Tests.Collision
{
    /// <summary>Triangle-mesh colliders: distances equal the analytic shape they tessellate; particles rest on them.</summary>
    public class MeshColliderTests
    {
        /// <summary>A box of half extents h as 12 outward-wound triangles, each face split into a grid for a deeper BVH.</summary>
        static CollisionMesh BoxMesh(float3 h, int grid)
        {
            var vertices = new List<float3>();
            var triangles = new List<int3>();
            for (int axis = 0; axis < 3; axis++)
                for (int side = -1; side <= 1; side += 2)
                {
                    int u = (axis + 1) % 3, v = (axis + 2) % 3;
                    int start = vertices.Count;
                    for (int i = 0; i <= grid; i++)
                        for (int j = 0; j <= grid; j++)
                        {
                            var p = new float3();
                            p[axis] = side * h[axis];
                            p[u] = (2f * i / grid - 1f) * h[u];
                            p[v] = (2f * j / grid - 1f) * h[v];
                            vertices.Add(p);
                        }
                    for (int i = 0; i < grid; i++)
                        for (int j = 0; j < grid; j++)
                        {
                            int a = start + i * (grid + 1) + j, b = a + grid + 1, c = b + 1, d = a + 1;
                            if (side > 0) { triangles.Add(new int3(a, b, c)); triangles.Add(new int3(a, c, d)); }
                            else { triangles.Add(new int3(a, c, b)); triangles.Add(new int3(a, d, c)); }
                        }
                }
            return new CollisionMesh(Weld(vertices, triangles), triangles);
        }

        /// <summary>Merges coincident vertices so shared edges are shared indices (a closed mesh).</summary>
        static List<float3> Weld(List<float3> vertices, List<int3> triangles)
        {
            var unique = new List<float3>();
            var map = new int[vertices.Count];
            for (int i = 0; i < vertices.Count; i++)
            {
                int found = unique.FindIndex(u => math.distancesq(u, vertices[i]) < 1e-12f);
                if (found < 0) { found = unique.Count; unique.Add(vertices[i]); }
                map[i] = found;
            }
            for (int t = 0; t < triangles.Count; t++) triangles[t] = new int3(map[triangles[t].x], map[triangles[t].y], map[triangles[t].z]);
            return unique;
        }

        [Test]
        public void MeshBoxDistanceEqualsTheAnalyticBox()
        {
            var h = new float3(0.6f, 0.3f, 0.9f);
            var mesh = BoxMesh(h, 3);
            Assert.That(mesh.IsClosed, Is.True);
            var set = MeshSet.Create(new[] { mesh });
            try
            {
                var rotation = quaternion.Euler(new float3(0.3f, 1.1f, -0.4f));
                var meshShape = ColliderShape.Mesh(0, new float3(1f, 2f, 3f), rotation);
                var boxShape = ColliderShape.Box(new float3(1f, 2f, 3f), h, rotation);
                var random = new System.Random(3);
                float R() => (float)(random.NextDouble() * 3.0 - 1.5);
                for (int q = 0; q < 300; q++)
                {
                    float3 p = new float3(1f, 2f, 3f) + new float3(R(), R(), R());
                    float expected = ColliderGeometry.SignedDistance(boxShape, p, out float3 boxNormal);
                    float actual = ColliderGeometry.SignedDistance(meshShape, p, set, out float3 meshNormal);
                    Assert.That(actual, Is.EqualTo(expected).Within(1e-4f), $"query {p}");
                    if (math.abs(expected) > 0.05f && expected > 0f) Assert.That(math.dot(meshNormal, boxNormal), Is.GreaterThan(0.999f));
                }
            }
            finally { set.Dispose(); }
        }

        [Test]
        public void OpenMeshIsAShellAndBadMeshesAreRejected()
        {
            var sheet = new CollisionMesh(new[] { new float3(-1f, 0f, -1f), new float3(1f, 0f, -1f), new float3(1f, 0f, 1f), new float3(-1f, 0f, 1f) },
                new[] { new int3(0, 2, 1), new int3(0, 3, 2) });
            Assert.That(sheet.IsClosed, Is.False);
            var set = MeshSet.Create(new[] { sheet });
            try
            {
                Assert.That(MeshGeometry.SignedDistance(set, 0, new float3(0.2f, -0.5f, 0f), out _), Is.EqualTo(0.5f).Within(1e-6f), "no inside for an open mesh");
            }
            finally { set.Dispose(); }
            Assert.Throws<System.ArgumentException>(() => new CollisionMesh(new[] { float3.zero, new float3(1f, 0f, 0f) }, new[] { new int3(0, 1, 2) }));
            Assert.Throws<System.ArgumentException>(() => new CollisionMesh(new[] { new float3(float.NaN, 0f, 0f), float3.zero, new float3(0f, 1f, 0f) }, new[] { new int3(0, 1, 2) }));
        }

        [Test]
        public void ParticleDroppedOnAMeshBoxRestsOnItsTop()
        {
            var mesh = BoxMesh(new float3(1f, 0.05f, 1f), 2);
            var particle = new Particle { Position = new float3(0.1f, 1f, 0.2f), Mass = 1f, Radius = 0.05f };
            using var collisions = new CollisionSolver(new[] { ColliderShape.Mesh(0, float3.zero, quaternion.identity) }, new[] { mesh }, CollisionSettings.Default);
            using var sim = CollisionBodies.Simulate(new VerletParticleSystem(new[] { particle }, null, null), collisions, 10);
            for (int f = 0; f < 120; f++) sim.Step();
            Assert.That(sim.System.Positions[0].y, Is.EqualTo(0.1f).Within(1e-3f), "radius above the 0.05 m top face");
        }

        [Test]
        public void FastParticleDoesNotTunnelThroughAThinMesh()
        {
            var mesh = BoxMesh(new float3(0.02f, 1f, 1f), 1);
            var particle = new Particle { Position = new float3(-1f, 0.1f, 0f), Mass = 1f, Radius = 0.05f };
            using var collisions = new CollisionSolver(new[] { ColliderShape.Mesh(0, float3.zero, quaternion.identity) }, new[] { mesh }, CollisionSettings.Default);
            using var sim = CollisionBodies.Simulate(new VerletParticleSystem(new[] { particle }, null, null), collisions, 4, 0f);
            sim.SetVelocity(0, new float3(200f, 0f, 0f));
            for (int f = 0; f < 20; f++)
            {
                sim.Step();
                Assert.That(sim.System.Positions[0].x, Is.LessThan(-0.02f), $"frame {f}");
            }
        }
    }
}
