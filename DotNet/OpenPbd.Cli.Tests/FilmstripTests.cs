using System;
using System.IO;
using NUnit.Framework;
using OpenPbd.Diagnostics;
using OpenPbd.Dynamics;
using Unity.Mathematics;

namespace OpenPbd.Cli.Tests
{
    /// <summary>simulate --png: the filmstrip's pixels carry the gizmos' strain colours, its pins and its layout.</summary>
    [NonParallelizable]
    public class FilmstripTests
    {
        static string Sample(string name)
        {
            for (var d = new DirectoryInfo(TestContext.CurrentContext.TestDirectory); d != null; d = d.Parent)
            {
                var path = Path.Combine(d.FullName, "Assets", "Resources", "OpenPbd", name);
                if (File.Exists(path)) return path;
            }
            throw new FileNotFoundException(name);
        }

        static void AssertPixel(PngImage image, float2 p, float4 color, string what) => PixelAssert.At(image, p, color, what);

        [Test]
        public void ASticksStrainGivesItsGizmoColour()
        {
            // Stick 0-1 at its rest length (strain 0: grey), stick 1-2 at 1.1 x its rest length (+10 %: fully red).
            var particles = new[]
            {
                new Particle { Position = new float3(0f, 0f, 0f), Mass = 1f },
                new Particle { Position = new float3(1f, 0f, 0f), Mass = 1f },
                new Particle { Position = new float3(2.1f, 0f, 0f), Mass = 1f },
            };
            var sticks = new[]
            {
                new Stick { A = 0, B = 1, RestLength = 1f, Stiffness = 1f },
                new Stick { A = 1, B = 2, RestLength = 1f, Stiffness = 1f },
            };
            using var system = new VerletParticleSystem(particles, sticks, new[] { new Pin { Particle = 0, Anchor = float3.zero } });
            var film = new FilmstripWriter(Path.Combine(Path.GetTempPath(), "unused.png"), new[] { 0 }, 0f, 0f, null, null);
            film.Capture(0, 0, system);
            var image = film.Render();
            Assert.AreEqual(FilmstripWriter.PanelSize, image.Width);
            Assert.AreEqual(FilmstripWriter.PanelSize + FilmstripWriter.LabelHeight, image.Height);
            float2 a = film.ToPixel(0, particles[0].Position), b = film.ToPixel(0, particles[1].Position), c = film.ToPixel(0, particles[2].Position);
            Assert.That(b.x - a.x, Is.GreaterThan(40f), "the body fills the panel");
            Assert.AreEqual(a.y, b.y, 1e-3f, "camera 0,0 looks along +z: x is horizontal");
            AssertPixel(image, (a + b) * 0.5f, StrainColors.Rest, "strain 0 is grey (0.5, 0.5, 0.5)");
            AssertPixel(image, (b + c) * 0.5f, StrainColors.Stretched, "+10 % is red (1, 0, 0)");
            AssertPixel(image, a + new float2(3f, -3f), StrainColors.Pin, "the pin");
            AssertPixel(image, (a + b) * 0.5f + new float2(0f, 20f), GizmoPictureCommand.Background, "nothing drawn off the body");
        }

        [Test]
        public void SimulateWritesOnePanelPerChosenFrame()
        {
            string png = Path.Combine(Path.GetTempPath(), $"openpbd-film-{Guid.NewGuid():N}.png");
            try
            {
                var (code, output, errors) = Cli.Run("simulate", Sample("chain.json"), "--frames", "20", "--png", png, "--png-frames", "0,10,20", "--camera", "30,15");
                Assert.That(code, Is.EqualTo(0), errors);
                Assert.That(output, Does.Contain("3 frames"));
                var bytes = File.ReadAllBytes(png);
                int width = (bytes[16] << 24) | (bytes[17] << 16) | (bytes[18] << 8) | bytes[19];
                Assert.AreEqual(3 * FilmstripWriter.PanelSize + 2 * FilmstripWriter.Gap, width, "three panels side by side");
                Assert.That(Cli.Run("simulate", Sample("chain.json"), "--frames", "5", "--png", png, "--png-frames", "9").code, Is.EqualTo(2), "a frame after the run");
                Assert.That(Cli.Run("simulate", Sample("chain.json"), "--png", png, "--camera", "up").code, Is.EqualTo(2));
            }
            finally { File.Delete(png); }
        }

        [Test]
        public void SimulateWritesAnAnimatedGifOfOnePanelEveryKFrames()
        {
            string gif = Path.Combine(Path.GetTempPath(), $"openpbd-run-{Guid.NewGuid():N}.gif");
            try
            {
                var (code, output, errors) = Cli.Run("simulate", Sample("chain.json"), "--frames", "20", "--gif", gif, "--gif-every", "5");
                Assert.That(code, Is.EqualTo(0), errors);
                Assert.That(output, Does.Contain("5 pictures, one every 5 frames"), "frames 0, 5, 10, 15 and 20");
                var bytes = File.ReadAllBytes(gif);
                var info = Sdcb.SimdCodecs.Gif.GifDecoder.ReadInfo(bytes);
                Assert.That(info.FrameCount, Is.EqualTo(5));
                Assert.That(info.Width, Is.EqualTo(FilmstripWriter.PanelSize), "one panel a picture");
                Assert.That(info.Height, Is.EqualTo(FilmstripWriter.PanelSize + FilmstripWriter.LabelHeight));
                var first = Sdcb.SimdCodecs.Gif.GifDecoder.Decode(bytes);
                int corner = 4 * ((first.Height - 1) * first.Width + (first.Width - 1));
                Assert.That(first.Rgba[corner + 3], Is.EqualTo(255), "opaque");
                Assert.That(Cli.Run("simulate", Sample("chain.json"), "--gif", Path.GetTempPath()).code, Is.EqualTo(2), "a folder is refused");
                Assert.That(Cli.Run("simulate", Sample("chain.json"), "--gif", gif, "--gif-every", "0").code, Is.EqualTo(2), "every 0 frames is refused");
            }
            finally { File.Delete(gif); }
        }
    }
}
