using NUnit.Framework;
using OpenPbd.Assets;

namespace OpenPbd.Tests
{
    /// <summary>Loading configurations from the host project's Resources/OpenPbd folder.</summary>
    public class SoftbodyResourcesTests
    {
        static void RequireSamples()
        {
            if (UnityEngine.Resources.Load<UnityEngine.TextAsset>("OpenPbd/chain") == null)
                Assert.Ignore("the host project's Resources/OpenPbd samples are not in this project");
        }

        [Test]
        public void JsonConfigurationLoadsAsATextAsset()
        {
            RequireSamples();
            var read = SoftbodyResources.Load("OpenPbd/chain");
            Assert.That(read.Succeeded, Is.True);
            Assert.That(read.Config.Particles.Count, Is.EqualTo(20));
        }

        [Test]
        public void MissingResourceIsNull()
        {
            RequireSamples();
            Assert.That(SoftbodyResources.Load("OpenPbd/no-such-body"), Is.Null);
        }
    }
}
