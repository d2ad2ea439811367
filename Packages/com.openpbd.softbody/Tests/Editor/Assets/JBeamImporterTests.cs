using System.Linq;
using NUnit.Framework;
using OpenPbd.Assets;
using OpenPbd.IO;
using UnityEditor;

namespace OpenPbd.Editor.Tests.Assets
{
    public class JBeamImporterTests
    {
        const string SamplePath = "Assets/Resources/OpenPbd/hanging-box.jbeam";

        [Test]
        public void JBeamFileImportsAsASoftbodyConfigAsset()
        {
            var asset = AssetDatabase.LoadAssetAtPath<SoftbodyConfigAsset>(SamplePath);
            if (asset == null) Assert.Ignore($"{SamplePath} is not in this project (the package is installed without the host project)");
            Assert.That(asset.Format, Is.EqualTo(BodyFormat.JBeam));
            Assert.That(asset.name, Is.EqualTo("hanging-box"));
            Assert.That(asset.Errors, Is.Empty);
            Assert.That(asset.Warnings, Is.Empty);
            var read = asset.Read();
            Assert.That(read.Succeeded, Is.True);
            Assert.That(read.Config.Particles.Count, Is.EqualTo(9));
            Assert.That(read.Config.Sticks.Count, Is.EqualTo(20));
            Assert.That(read.Config.Pins.Count, Is.EqualTo(1));
            Assert.That(read.JBeamModel.Triangles.Count, Is.EqualTo(4), "two quads");
        }

        [Test]
        public void ImportedJBeamLoadsFromResourcesByPathWithoutExtension()
        {
            if (AssetDatabase.LoadAssetAtPath<SoftbodyConfigAsset>(SamplePath) == null) Assert.Ignore($"{SamplePath} is not in this project");
            var read = SoftbodyResources.Load("OpenPbd/hanging-box");
            Assert.That(read, Is.Not.Null);
            Assert.That(read.Succeeded, Is.True);
            Assert.That(read.Config.ParticleIds, Does.Contain("hook"));
        }

        [Test]
        public void LoaderWarningsAreKeptOnTheAssetWithTheirLines()
        {
            const string text = "{\"p\": {\"slotType\": \"main\",\n \"nodes\": [[\"id\", \"posX\", \"posY\", \"posZ\"], [\"a\", 0, 0, 0]],\n \"beams\": [[\"id1:\", \"id2:\"], [\"a\", \"ghost\"]]}}";
            var asset = SoftbodyConfigAsset.Create(text, "ghost.jbeam", BodyFormat.JBeam, out var read);
            Assert.That(read.Succeeded, Is.True);
            Assert.That(asset.Warnings.Single(), Does.StartWith("ghost.jbeam(3,"));
            Assert.That(asset.Warnings.Single(), Does.Contain("beam a-ghost dropped"));
        }
    }
}
