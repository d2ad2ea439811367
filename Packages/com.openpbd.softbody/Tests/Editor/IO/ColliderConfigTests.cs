using System.Linq;
using NUnit.Framework;
using OpenPbd.Collision;
using OpenPbd.IO;
using Unity.Mathematics;

namespace OpenPbd.Editor.Tests.IO
{
    public class ColliderConfigTests
    {
        const string Head = @"{ ""format"": ""openpbd-softbody"", ""version"": 1, ""solver"": { ""radius"": 0.03, ""maxDepenetrationSpeed"": 2 },
  ""particles"": [ { ""id"": ""p"", ""position"": [0, 1, 0], ""radius"": 0.05 } ],
  ""colliders"": [
";

        static ConfigReadResult Read(string colliders) => ParticleConfigReader.Read(Head + colliders + "\n] }", "c.json");

        [Test]
        public void EveryColliderTypeIsRead()
        {
            var r = Read(@"    { ""type"": ""plane"", ""point"": [0, 0, 0], ""normal"": [0, 2, 0], ""friction"": 0.4, ""restitution"": 0.3 },
    { ""type"": ""sphere"", ""center"": [0, 1, 0], ""radius"": 0.5, ""velocity"": [1, 0, 0] },
    { ""type"": ""box"", ""center"": [0, 0, 0], ""halfExtents"": [1, 0.05, 1], ""rotation"": [0, 0, 0, 2], ""angularVelocity"": [0, 1, 0] },
    { ""type"": ""capsule"", ""a"": [0, 0, 0], ""b"": [0, 1, 0], ""radius"": 0.2, ""staticFriction"": 0.9, ""dynamicFriction"": 0.7 },
    { ""type"": ""mesh"", ""vertices"": [[0, 0, 0], [1, 0, 0], [0, 0, 1]], ""triangles"": [[0, 2, 1]] }");
            Assert.That(r.Errors.Select(e => e.ToString()), Is.Empty);
            var c = r.Config;
            Assert.That(c.Colliders.Select(s => s.Type), Is.EqualTo(new[] { ColliderType.Plane, ColliderType.Sphere, ColliderType.Box, ColliderType.Capsule, ColliderType.Mesh }));
            Assert.That(c.Colliders[0].StaticFriction, Is.EqualTo(0.4f));
            Assert.That(c.Colliders[0].Restitution, Is.EqualTo(0.3f));
            Assert.That(ColliderGeometry.SignedDistance(c.Colliders[0], new float3(0f, 2f, 0f), out _), Is.EqualTo(2f).Within(1e-6f), "normal normalised");
            Assert.That(c.Colliders[1].Velocity.x, Is.EqualTo(1f));
            Assert.That(math.length(c.Colliders[2].Rotation.value), Is.EqualTo(1f).Within(1e-6f), "rotation normalised");
            Assert.That(c.Colliders[2].AngularVelocity.y, Is.EqualTo(1f));
            Assert.That(c.Colliders[3].HalfHeight, Is.EqualTo(0.5f).Within(1e-6f));
            Assert.That(c.Colliders[3].DynamicFriction, Is.EqualTo(0.7f));
            Assert.That(c.Meshes.Count, Is.EqualTo(1));
            Assert.That(c.Collision.DefaultRadius, Is.EqualTo(0.03f));
            Assert.That(c.Collision.MaxDepenetrationSpeed, Is.EqualTo(2f));
            Assert.That(c.Particles[0].Radius, Is.EqualTo(0.05f));
        }

        [TestCase(@"{ ""type"": ""cone"" }", "colliders[0].type", "type must be")]
        [TestCase(@"{ ""type"": ""sphere"", ""center"": [0, 0, 0] }", "colliders[0]", "missing required \"radius\"")]
        [TestCase(@"{ ""type"": ""sphere"", ""center"": [0, 0, 0], ""radius"": -1 }", "colliders[0].radius", "must be positive")]
        [TestCase(@"{ ""type"": ""box"", ""center"": [0, 0, 0], ""halfExtents"": [1, 1, 1], ""rotation"": [0, 0, 1] }", "colliders[0].rotation", "quaternion")]
        [TestCase(@"{ ""type"": ""plane"", ""point"": [0, 0, 0], ""normal"": [0, 0, 0] }", "colliders[0].normal", "must not be zero")]
        [TestCase(@"{ ""type"": ""mesh"", ""vertices"": [[0, 0, 0]], ""triangles"": [[0, 1, 2]] }", "colliders[0].triangles[0]", "outside")]
        [TestCase(@"{ ""type"": ""sphere"", ""center"": [0, 0, 0], ""radius"": 1, ""restitution"": 3 }", "colliders[0].restitution", "restitution must be in [0, 1]")]
        public void BadCollidersAreReportedWithTheirPath(string collider, string path, string message)
        {
            var r = Read("    " + collider);
            Assert.That(r.Succeeded, Is.False);
            Assert.That(r.Errors[0].Path, Is.EqualTo(path));
            Assert.That(r.Errors[0].Message, Does.Contain(message));
            Assert.That(r.Errors[0].Line, Is.EqualTo(4));
        }

        [Test]
        public void ConfigWithCollidersSimulatesAgainstThem()
        {
            var r = Read(@"    { ""type"": ""plane"", ""point"": [0, 0, 0], ""normal"": [0, 1, 0] }");
            using var sim = r.Config.CreateSimulation();
            Assert.That(sim.GetConstraintSolver<CollisionSolver>(), Is.Not.Null);
            for (int f = 0; f < 120; f++) sim.Step();
            Assert.That(sim.System.Positions[0].y, Is.EqualTo(0.05f).Within(1e-3f), "rests on the plane at its radius");
        }
    }
}
