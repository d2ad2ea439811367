using System;
using NUnit.Framework;
using OpenPbd.Collision;
using OpenPbd.Dynamics;
using OpenPbd.Editor.Tests.Solver;
using OpenPbd.Solver;
using Unity.Mathematics;

namespace OpenPbd.Editor.Tests.Collision
{
    /// <summary>Contacts against physics: resting, restitution, friction, tunnelling, depenetration, crushing.</summary>
    public class ContactTests
    {
        static float MinY(VerletParticleSystem s)
        {
            float y = float.PositiveInfinity;
            for (int i = 0; i < s.ParticleCount; i++) y = math.min(y, s.Positions[i].y - s.Radii[i]);
            return y;
        }

        [Test]
        public void JellyCubeComesToRestOnThePlane()
        {
            using var collisions = new CollisionSolver(new[] { CollisionBodies.Ground() }, CollisionSettings.Default);
            using var sim = CollisionBodies.Simulate(CollisionBodies.Jelly(4, 0.1f, new float3(0f, 0.3f, 0f), 1e-5f, 0.02f), collisions);
            for (int f = 0; f < 180; f++) sim.Step();
            var settled = sim.System.Positions.ToArray();
            for (int f = 0; f < 300; f++)
            {
                sim.Step();
                Assert.That(MinY(sim.System), Is.GreaterThan(-1e-4f), $"penetration at frame {f}");
            }
            for (int i = 0; i < settled.Length; i++)
                Assert.That(math.distance(settled[i], sim.System.Positions[i]), Is.LessThan(0.01f), $"drift of particle {i}");
        }

        static float Apex(float restitution, int bounces)
        {
            var particle = new Particle { Position = new float3(0f, 1f, 0f), Mass = 1f, Radius = 0.05f };
            using var collisions = new CollisionSolver(new[] { CollisionBodies.Ground(0f, restitution) }, CollisionSettings.Default);
            using var sim = CollisionBodies.Simulate(new VerletParticleSystem(new[] { particle }, null, null), collisions, 20);
            float apex = 0f, previous = 1f;
            bool rising = false;
            int seen = 0;
            for (int f = 0; f < 600 && seen < bounces; f++)
            {
                sim.Step();
                float y = sim.System.Positions[0].y - 0.05f;
                if (y > previous) rising = true;
                else if (rising) { apex = previous; rising = false; seen++; }
                previous = y;
                Assert.That(y, Is.LessThan(0.95f + 1e-3f), "never above the drop height");
            }
            return seen == bounces ? apex : 0f;
        }

        [TestCase(0.5f)]
        [TestCase(0.9f)]
        public void BounceApexIsRestitutionSquaredOfTheDropHeight(float e)
        {
            Assert.That(Apex(e, 1) / 0.95f, Is.EqualTo(e * e).Within(0.02f));
        }

        [Test]
        public void ZeroRestitutionDoesNotBounce() => Assert.That(Apex(0f, 1), Is.LessThan(1e-3f));

        static float SlideDistance(float thetaDegrees, float mu, int frames, out float time)
        {
            float theta = math.radians(thetaDegrees);
            var normal = new float3(-math.sin(theta), math.cos(theta), 0f);
            var slope = ColliderShape.Plane(float3.zero, normal);
            slope.StaticFriction = slope.DynamicFriction = mu;
            float r = 0.05f;
            var particle = new Particle { Position = normal * r, Mass = 1f, Radius = r };
            using var collisions = new CollisionSolver(new[] { slope }, CollisionSettings.Default);
            using var sim = CollisionBodies.Simulate(new VerletParticleSystem(new[] { particle }, null, null), collisions, 20, -10f);
            for (int f = 0; f < frames; f++) sim.Step();
            time = (float)sim.Time;
            return math.length(sim.System.Positions[0] - normal * r);
        }

        [TestCase(30f, 0.3f)]
        [TestCase(45f, 0.5f)]
        public void SlidingAcceleratesAtGTimesSinMinusMuCos(float thetaDegrees, float mu)
        {
            float theta = math.radians(thetaDegrees);
            float distance = SlideDistance(thetaDegrees, mu, 60, out float t);
            float expected = 0.5f * 10f * (math.sin(theta) - mu * math.cos(theta)) * t * t;
            Assert.That(distance, Is.EqualTo(expected).Within(0.02f * expected));
        }

        [Test]
        public void StaticFrictionHoldsBelowTheFrictionAngle() =>
            Assert.That(SlideDistance(20f, 0.5f, 120, out _), Is.LessThan(1e-4f));

        [Test]
        public void FastParticleNeverTunnelsThroughAThinBox()
        {
            var wall = ColliderShape.Box(new float3(0f, 0f, 0f), new float3(0.05f, 1f, 1f), quaternion.identity);
            var particle = new Particle { Position = new float3(-2f, 0f, 0f), Mass = 1f, Radius = 0.05f };
            using var collisions = new CollisionSolver(new[] { wall }, CollisionSettings.Default);
            using var sim = CollisionBodies.Simulate(new VerletParticleSystem(new[] { particle }, null, null), collisions, 4, 0f);
            sim.SetVelocity(0, new float3(300f, 0f, 0f));
            for (int f = 0; f < 30; f++)
            {
                sim.Step();
                Assert.That(sim.System.Positions[0].x, Is.LessThan(-0.05f + 1e-4f), $"frame {f}");
            }
        }

        [Test]
        public void SoftCubeAt50MetresPerSecondStaysInFrontOfAThinBox()
        {
            var wall = ColliderShape.Box(new float3(1f, 0f, 0f), new float3(0.01f, 2f, 2f), quaternion.identity);
            var body = CollisionBodies.Jelly(3, 0.1f, new float3(0f, 0f, 0f), 1e-4f, 0.02f);
            using var collisions = new CollisionSolver(new[] { wall }, CollisionSettings.Default);
            using var sim = CollisionBodies.Simulate(body, collisions, 4, 0f);
            for (int i = 0; i < body.ParticleCount; i++) sim.SetVelocity(i, new float3(50f, 0f, 0f));
            for (int f = 0; f < 30; f++)
            {
                sim.Step();
                for (int i = 0; i < body.ParticleCount; i++)
                {
                    Assert.That(body.Positions[i].x, Is.LessThan(0.99f - 0.02f + 1e-3f), $"particle {i} at frame {f}");
                    Assert.That(math.all(math.isfinite(body.Positions[i])), Is.True);
                }
            }
        }

        [Test]
        public void ParticleStartingInsideLeavesNoFasterThanTheCap()
        {
            var settings = CollisionSettings.Default;
            settings.MaxDepenetrationSpeed = 0.5f;
            var box = ColliderShape.Box(float3.zero, new float3(1f, 1f, 1f), quaternion.identity);
            var particle = new Particle { Position = new float3(0f, 0.7f, 0f), Mass = 1f, Radius = 0.05f };
            using var collisions = new CollisionSolver(new[] { box }, settings);
            using var sim = CollisionBodies.Simulate(new VerletParticleSystem(new[] { particle }, null, null), collisions, 10, 0f);
            for (int f = 0; f < 60; f++)
            {
                sim.Step();
                Assert.That(math.length(sim.Velocity(0)), Is.LessThanOrEqualTo(0.5f + 1e-4f), $"frame {f}");
            }
            Assert.That(sim.System.Positions[0].y, Is.GreaterThanOrEqualTo(1.05f - 1e-4f), "it got out");
        }

        [Test]
        public void MovingBoxCrushesASoftCubeWithoutNaNOrPassThrough()
        {
            // Figure 16 of the thesis: a kinematic box moves down onto a soft body resting on the ground and stops 0.12 m up.
            var body = CollisionBodies.Jelly(4, 0.1f, new float3(-0.15f, 0.02f, -0.15f), 1e-4f, 0.02f);
            var press = ColliderShape.Box(new float3(0f, 0.6f, 0f), new float3(0.5f, 0.1f, 0.5f), quaternion.identity);
            press.Velocity = new float3(0f, -0.5f, 0f);
            using var collisions = new CollisionSolver(new[] { CollisionBodies.Ground(), press }, CollisionSettings.Default);
            using var sim = CollisionBodies.Simulate(body, collisions);
            for (int f = 0; f < 240; f++)
            {
                if (collisions.Colliders[1].Position.y - 0.1f <= 0.12f)
                {
                    var stopped = collisions.Colliders[1];
                    stopped.Velocity = float3.zero;
                    collisions.SetCollider(1, stopped);
                }
                sim.Step();
                float bottom = collisions.Colliders[1].Position.y - 0.1f;
                for (int i = 0; i < body.ParticleCount; i++)
                {
                    float3 p = body.Positions[i];
                    Assert.That(math.all(math.isfinite(p)), Is.True, $"particle {i} at frame {f}");
                    Assert.That(p.y, Is.GreaterThan(-0.02f), $"particle {i} through the ground at frame {f}");
                    Assert.That(p.y, Is.LessThan(bottom + 0.02f), $"particle {i} through the press at frame {f}");
                }
            }
            Assert.That(collisions.Colliders[1].Position.y - 0.1f, Is.LessThanOrEqualTo(0.125f), "the press went down");
        }

        [Test]
        public void FrictionCarriesARestingParticleAlongAMovingPlatform()
        {
            var platform = ColliderShape.Box(new float3(0f, -0.05f, 0f), new float3(5f, 0.05f, 5f), quaternion.identity);
            platform.Velocity = new float3(1f, 0f, 0f);
            platform.StaticFriction = platform.DynamicFriction = 1f;
            var particle = new Particle { Position = new float3(0f, 0.05f, 0f), Mass = 1f, Radius = 0.05f };
            using var collisions = new CollisionSolver(new[] { platform }, CollisionSettings.Default);
            using var sim = CollisionBodies.Simulate(new VerletParticleSystem(new[] { particle }, null, null), collisions, 10, -10f);
            for (int f = 0; f < 60; f++) sim.Step();
            Assert.That(sim.Velocity(0).x, Is.EqualTo(1f).Within(0.01f), "static friction: it moves with the platform");
            Assert.That(sim.System.Positions[0].y, Is.EqualTo(0.05f).Within(1e-3f));
        }

        [Test]
        public void SpinningPlatformCarriesAParticleOnACircle()
        {
            var turntable = ColliderShape.Box(new float3(0f, -0.05f, 0f), new float3(2f, 0.05f, 2f), quaternion.identity);
            turntable.AngularVelocity = new float3(0f, 1f, 0f);
            turntable.StaticFriction = turntable.DynamicFriction = 1.5f;
            var particle = new Particle { Position = new float3(0.5f, 0.05f, 0f), Mass = 1f, Radius = 0.05f };
            using var collisions = new CollisionSolver(new[] { turntable }, CollisionSettings.Default);
            using var sim = CollisionBodies.Simulate(new VerletParticleSystem(new[] { particle }, null, null), collisions, 10, -10f);
            for (int f = 0; f < 60; f++) sim.Step();
            var p = sim.System.Positions[0];
            Assert.That(math.length(p.xz), Is.EqualTo(0.5f).Within(0.01f), "stays at its radius");
            Assert.That(math.length(sim.Velocity(0)), Is.EqualTo(0.5f).Within(0.02f), "w r");
        }

        [Test]
        public void DistantCollidersAreLeftOutByTheBroadPhase()
        {
            var colliders = new ColliderShape[1001];
            colliders[0] = CollisionBodies.Ground();
            for (int c = 1; c < colliders.Length; c++) colliders[c] = ColliderShape.Sphere(new float3(100f + c, 50f, 0f), 0.5f);
            using var collisions = new CollisionSolver(colliders, CollisionSettings.Default);
            using var sim = CollisionBodies.Simulate(CollisionBodies.Jelly(3, 0.1f, new float3(0f, 0.02f, 0f), 1e-4f, 0.02f), collisions);
            sim.Step();
            Assert.That(collisions.ActiveColliderCount, Is.EqualTo(1));
            Assert.That(collisions.CandidateCount, Is.EqualTo(27));
        }

        [Test]
        public void TwoWayCouplingReturnsTheBodysWeightAsImpulse()
        {
            var settings = CollisionSettings.Default;
            settings.TwoWayCoupling = true;
            var particle = new Particle { Position = new float3(0f, 0.05f, 0f), Mass = 2f, Radius = 0.05f };
            using var collisions = new CollisionSolver(new[] { CollisionBodies.Ground() }, settings);
            using var sim = CollisionBodies.Simulate(new VerletParticleSystem(new[] { particle }, null, null), collisions, 10, -10f);
            for (int f = 0; f < 30; f++) sim.Step();
            Assert.That(collisions.LinearImpulses[0].y, Is.EqualTo(-2f * 10f / 60f).Within(1e-3f), "m g dt, pushing the ground down");
        }

        [Test]
        public void BadCollidersAreRejected()
        {
            var bad = ColliderShape.Sphere(new float3(float.NaN, 0f, 0f), 1f);
            var e = Assert.Throws<ArgumentException>(() => new CollisionSolver(new[] { bad }, CollisionSettings.Default));
            Assert.That(e.ParamName, Is.EqualTo("colliders[0].Position"));
            var bouncy = ColliderShape.Sphere(float3.zero, 1f);
            bouncy.Restitution = 2f;
            Assert.Throws<ArgumentException>(() => new CollisionSolver(new[] { bouncy }, CollisionSettings.Default));
        }
    }
}
