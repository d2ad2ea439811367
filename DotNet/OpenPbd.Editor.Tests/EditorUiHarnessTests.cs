using System.Collections.Generic;
using NUnit.Framework;
using OpenPbd.Dynamics;
using OpenPbd.UnityScene;
using Unity.Mathematics;
using UnityEngine;

namespace OpenPbd.Editor.Tests.Harness
{
    /// <summary>Harness-only: the editor's progress bar while a Skin binds (SkinProgressBar, loaded as the editor loads it).</summary>
    public class EditorUiHarnessTests
    {
        [Test]
        public void BindingShowsAndClearsTheProgressBar()
        {
            var particles = new List<Particle>();
            var sticks = new List<Stick>();
            for (int i = 0; i < 10; i++)
            {
                particles.Add(new Particle { Position = new float3(i * 0.1f, 0f, 0f), Mass = 1f });
                if (i > 0) sticks.Add(new Stick { A = i - 1, B = i, RestLength = 0.1f, Id = i - 1 });
            }
            var vertices = new Vector3[20000];
            for (int v = 0; v < vertices.Length; v++) vertices[v] = new Vector3(v * 1e-4f % 1f, 0.01f, 0f);
            var go = new GameObject("rope");
            var skin = go.AddComponent<Skin>();
            skin.mesh = new Mesh { vertices = vertices };
            var seen = new List<float>();
            void Watch(Skin s, float p) => seen.Add(UnityEditor.Harness.ProgressBar.Visible ? UnityEditor.Harness.ProgressBar.Progress : -1f);
            using (var system = new VerletParticleSystem(particles, sticks, new List<Pin>()))
            {
                int updates = UnityEditor.Harness.ProgressBar.Updates;
                Skin.BindingProgress += Watch; // after the editor's handler: sees what it showed
                try { skin.Bind(system); }
                finally
                {
                    Skin.BindingProgress -= Watch;
                    Object.DestroyImmediate(go);
                }
                Assert.That(UnityEditor.Harness.ProgressBar.Updates - updates, Is.GreaterThanOrEqualTo(2), "shown during the bind");
                Assert.That(UnityEditor.Harness.ProgressBar.Title, Is.EqualTo("OpenPBD Skin"));
                Assert.That(seen[0], Is.EqualTo(0f));
                Assert.That(seen.GetRange(0, seen.Count - 1).TrueForAll(p => p >= 0f && p < 1f), "visible with the progress so far");
                Assert.That(seen[seen.Count - 2], Is.GreaterThan(0.9f));
                Assert.That(seen[seen.Count - 1], Is.EqualTo(-1f), "hidden when done");
                Assert.That(UnityEditor.Harness.ProgressBar.Visible, Is.False, "cleared at the end");
            }
        }
    }
}
