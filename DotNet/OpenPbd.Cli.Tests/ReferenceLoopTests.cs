using NUnit.Framework;
using OpenPbd.Solver;
using Unity.Mathematics;

namespace OpenPbd.Cli.Tests
{
    /// <summary>The bench's C# copy of the C reference's loop solves what the package's sequential sweep solves.</summary>
    public class ReferenceLoopTests
    {
        [Test]
        public void TheReferenceLoopMovesTheClothAsTheSequentialSweepDoes()
        {
            using var system = BenchProblems.Cloth(8);
            system.OrderSticks(SolverMode.Sequential);
            var reference = new ReferenceLoop(system, BenchProblems.H);
            var context = new SubstepContext { H = BenchProblems.H, InvH = 1f / BenchProblems.H, HPrevious = BenchProblems.H, Iterations = 1, Mode = SolverMode.Sequential };
            var sweep = ProjectSticksJob.Over(system, context, 0, system.StickCount);
            for (int k = 0; k < 10; k++)
            {
                sweep.Execute();
                reference.Sweep();
            }
            float moved = 0f;
            for (int i = 0; i < system.ParticleCount; i++)
            {
                float3 package = system.Positions[i] + system.Displacements[i];
                Assert.That(math.distance(package, reference.Position(i)), Is.LessThan(1e-6f), $"particle {i}");
                moved = math.max(moved, math.distance(system.Positions[i], reference.Position(i)));
            }
            // The cloth is built 1 % off its rest lengths (0.0101 and 0.0099 m spacing against 0.01 m): the sweeps must correct it.
            Assert.That(moved, Is.GreaterThan(2e-5f), "the sticks moved the particles");
        }
    }
}
