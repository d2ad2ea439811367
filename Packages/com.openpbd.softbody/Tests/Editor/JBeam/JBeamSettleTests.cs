using System.Collections.Generic;
using NUnit.Framework;
using OpenPbd.JBeam;
using Unity.Mathematics;

namespace OpenPbd.Editor.Tests.JBeam
{
    public class JBeamSettleTests
    {
        [Test]
        public void HangingNodeSagsByTheStaticXpbdSpringFormula()
        {
            // A fixed node and a 5 kg node 1 m below on a 20 000 N/m beam with enough damping to settle: sag = m g / k.
            const string text = @"{ ""hang"": { ""slotType"": ""main"",
                ""nodes"": [ [""id"", ""posX"", ""posY"", ""posZ""], [""top"", 0, 0, 2, {""fixed"": true}], [""bob"", 0, 0, 1, {""nodeWeight"": 5}] ],
                ""beams"": [ [""id1:"", ""id2:""], [""top"", ""bob"", {""beamSpring"": 20000, ""beamDamp"": 600}] ] } }";
            var loaded = JBeamLoader.Load(new[] { new KeyValuePair<string, string>("hang.jbeam", text) });
            Assert.That(loaded.Errors, Is.Empty);
            var config = JBeamMapping.ToParticleConfig(loaded);
            var s = config.Solver;
            s.Gravity = new float3(0f, -10f, 0f);
            config.Solver = s;
            using var sim = config.CreateSimulation();
            for (int f = 0; f < 600; f++) sim.Step();
            int bob = config.ParticleIds.IndexOf("bob");
            float sag = 1f - (sim.System.Positions[config.ParticleIds.IndexOf("top")].y - sim.System.Positions[bob].y);
            Assert.That(-sag, Is.EqualTo(5f * 10f / 20000f).Within(1e-3f * 5f * 10f / 20000f + 1e-6f), "stretch = m g alpha");
            Assert.That(math.all(math.isfinite(sim.System.Positions[bob])), Is.True);
        }
    }
}
