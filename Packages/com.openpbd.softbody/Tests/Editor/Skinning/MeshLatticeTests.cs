using System;
using NUnit.Framework;
using OpenPbd.Collision;
using OpenPbd.Lattice;
using Unity.Mathematics;

namespace OpenPbd.Editor.Tests.Skinning
{
    /// <summary>The particle lattice generated inside closed meshes: its count, its sticks, its mass and its bounds.</summary>
    public class MeshLatticeTests
    {
        static LatticeSettings Settings(float spacing, bool surfaceOnly = false) =>
            new LatticeSettings { Spacing = spacing, Density = 800f, SurfaceOnly = surfaceOnly };

        [Test]
        public void UnitCubeAtQuarterSpacingIsAFourCubedLattice()
        {
            var cube = TestMesh.Box(new float3(0.5f), new float3(1f), 2);
            var config = MeshLattice.Build(cube.Vertices, cube.Triangles, Settings(0.25f));
            Assert.That(config.Particles.Count, Is.EqualTo(64), "(1 / 0.25)^3 cell centres");
            // n^3 lattice, n = 4: face 3 n^2 (n-1) = 144, edge 6 n (n-1)^2 = 216, corner 4 (n-1)^3 = 108.
            int face = 0, edge = 0, corner = 0;
            foreach (var stick in config.Sticks)
            {
                float ratio = stick.RestLength / 0.25f;
                if (math.abs(ratio - 1f) < 1e-4f) face++;
                else if (math.abs(ratio - math.sqrt(2f)) < 1e-4f) edge++;
                else if (math.abs(ratio - math.sqrt(3f)) < 1e-4f) corner++;
                Assert.That(math.distance(config.Particles[stick.A].Position, config.Particles[stick.B].Position), Is.EqualTo(stick.RestLength).Within(1e-5f));
            }
            Assert.That(face, Is.EqualTo(144));
            Assert.That(edge, Is.EqualTo(216));
            Assert.That(corner, Is.EqualTo(108));
            Assert.That(config.Sticks.Count, Is.EqualTo(468));
            foreach (var p in config.Particles)
            {
                float3 c = (p.Position - 0.125f) / 0.25f;
                Assert.That(math.all(math.abs(c - math.round(c)) < 1e-4f), $"{p.Position} is a cell centre 0.125 + 0.25 k");
            }
        }

        [Test]
        public void TotalMassIsDensityTimesVolume()
        {
            var box = TestMesh.Box(new float3(0.1f, 2f, -0.3f), new float3(1f, 0.5f, 2f), 3);
            foreach (bool surface in new[] { false, true })
            {
                var config = MeshLattice.Build(box.Vertices, box.Triangles, Settings(0.1f, surface));
                double mass = 0;
                foreach (var p in config.Particles) mass += p.Mass;
                Assert.That(mass, Is.EqualTo(800.0 * 1.0 * 0.5 * 2.0).Within(1e-3), surface ? "shell" : "volume");
            }
        }

        [Test]
        public void SphereLatticeLiesInsideTheSphere()
        {
            const float radius = 0.5f;
            var sphere = TestMesh.Sphere(new float3(1f, 2f, 3f), radius, 24, 48);
            var config = MeshLattice.Build(sphere.Vertices, sphere.Triangles, Settings(0.1f));
            double mass = 0;
            foreach (var p in config.Particles)
            {
                Assert.That(math.distance(p.Position, new float3(1f, 2f, 3f)), Is.LessThan(radius));
                mass += p.Mass;
            }
            // The count approaches the sphere's volume over s^3 (4/3 pi 0.5^3 / 0.001 = 524); the mesh volume is a bit less.
            Assert.That(config.Particles.Count, Is.EqualTo(524).Within(524 / 10));
            double meshVolume = 4.0 / 3.0 * Math.PI * radius * radius * radius;
            Assert.That(mass, Is.EqualTo(800.0 * meshVolume).Within(800.0 * meshVolume * 0.02), "the 24 x 48 UV sphere holds 98-100 % of the sphere's volume");
        }

        [Test]
        public void SurfaceOnlyKeepsTheShell()
        {
            var cube = TestMesh.Box(new float3(0f), new float3(1f), 1);
            var full = MeshLattice.Build(cube.Vertices, cube.Triangles, Settings(0.1f));
            var shell = MeshLattice.Build(cube.Vertices, cube.Triangles, Settings(0.1f, true));
            Assert.That(full.Particles.Count, Is.EqualTo(1000));
            Assert.That(shell.Particles.Count, Is.EqualTo(1000 - 8 * 8 * 8), "10^3 cells less the 8^3 interior");
        }

        [Test]
        public void CubeVolumeByDivergenceTheorem()
        {
            var box = TestMesh.Box(new float3(3f, -1f, 2f), new float3(2f, 3f, 4f), 2);
            Assert.That(MeshLattice.Volume(new CollisionMesh(box.Vertices, box.Triangles)), Is.EqualTo(24f).Within(1e-3f));
        }

        [Test]
        public void BadInputIsRejectedWithTheReason()
        {
            var cube = TestMesh.Box(new float3(0f), new float3(1f), 1);
            Assert.That(() => MeshLattice.Build(cube.Vertices, cube.Triangles, Settings(0f)), Throws.ArgumentException.With.Message.Contains("Spacing"));
            Assert.That(() => MeshLattice.Build(cube.Vertices, cube.Triangles, Settings(float.NaN)), Throws.ArgumentException.With.Message.Contains("NaN"));
            Assert.That(() => MeshLattice.Build(cube.Vertices, cube.Triangles, Settings(1e-4f)), Throws.ArgumentException.With.Message.Contains("cells"));
            var sphere = TestMesh.Sphere(float3.zero, 0.5f, 8, 16);
            // 2 x 2 x 2 cells of 0.9: centres 0.78 from the centre, outside the sphere.
            Assert.That(() => MeshLattice.Build(sphere.Vertices, sphere.Triangles, Settings(0.9f)), Throws.ArgumentException.With.Message.Contains("smaller spacing"));
            var open = TestMesh.Box(new float3(0f), new float3(1f), 1);
            open.Triangles.RemoveAt(0);
            Assert.That(() => MeshLattice.Build(open.Vertices, open.Triangles, Settings(0.1f)), Throws.ArgumentException.With.Message.Contains("not closed"));
            cube.Triangles[0] = new int3(0, 1, 999);
            Assert.That(() => MeshLattice.Build(cube.Vertices, cube.Triangles, Settings(0.1f)), Throws.ArgumentException.With.Message.Contains("999"));
        }
    }
}
