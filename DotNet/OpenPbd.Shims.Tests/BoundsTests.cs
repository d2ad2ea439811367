using System;
using System.Collections.Generic;
using NUnit.Framework;
using UnityEngine;

namespace OpenPbd.Shims.Tests
{
    /// <summary>
    /// Bounds conventions: Mesh.bounds and RecalculateBounds, Renderer.bounds (world) and localBounds, and a
    /// SkinnedMeshRenderer's local bounds in its root bone's space (its own Transform's without a root bone); Encapsulate
    /// and SetMinMax as in Runtime/Export/Geometry/Bounds.cs.
    /// </summary>
    public class BoundsTests
    {
        readonly List<UnityEngine.Object> m_Objects = new List<UnityEngine.Object>();

        [TearDown]
        public void DestroyObjects()
        {
            foreach (var o in m_Objects) UnityEngine.Object.DestroyImmediate(o);
            m_Objects.Clear();
        }

        static void Near(Vector3 expected, Vector3 actual, string what) =>
            Assert.That(Vector3.Distance(expected, actual), Is.LessThan(1e-5f), $"{what}: expected {expected}, got {actual}");

        [Test]
        public void MeshBoundsAreRecalculatedFromTheVerticesWhenAskedOrWhenTrianglesAreSet()
        {
            var mesh = new Mesh();
            m_Objects.Add(mesh);
            Assert.That(mesh.bounds.size, Is.EqualTo(Vector3.zero), "a new mesh has empty bounds");
            mesh.vertices = new[] { new Vector3(-1f, 0f, 2f), new Vector3(3f, 4f, 2f), new Vector3(1f, -2f, 6f) };
            Assert.That(mesh.bounds.size, Is.EqualTo(Vector3.zero), "setting vertices does not recalculate");
            mesh.RecalculateBounds();
            Near(new Vector3(1f, 1f, 4f), mesh.bounds.center, "center");
            Near(new Vector3(4f, 6f, 4f), mesh.bounds.size, "size");
            mesh.vertices = new[] { Vector3.zero, Vector3.one, 2f * Vector3.one };
            Near(new Vector3(4f, 6f, 4f), mesh.bounds.size, "still the old bounds");
            mesh.triangles = new[] { 0, 1, 2 };
            Near(Vector3.one, mesh.bounds.center, "assigning triangles recalculates");
            Near(2f * Vector3.one, mesh.bounds.size, "size after triangles");
            mesh.bounds = new Bounds(Vector3.up, Vector3.one);
            Assert.That(mesh.bounds.center, Is.EqualTo(Vector3.up), "settable");
            var copy = UnityEngine.Object.Instantiate(mesh);
            m_Objects.Add(copy);
            Assert.That(copy.bounds.center, Is.EqualTo(Vector3.up), "Instantiate copies the bounds");
        }

        SkinnedMeshRenderer Renderer(out Transform rootBone)
        {
            var go = new GameObject("skin");
            m_Objects.Add(go);
            go.transform.position = new Vector3(100f, 0f, 0f);
            var root = new GameObject("root");
            m_Objects.Add(root);
            root.transform.position = new Vector3(1f, 2f, 3f);
            root.transform.rotation = Quaternion.Euler(0f, 90f, 0f); // local x -> world -z, local z -> world x
            rootBone = root.transform;
            return go.AddComponent<SkinnedMeshRenderer>();
        }

        [Test]
        public void SkinnedLocalBoundsAreInTheRootBonesSpace()
        {
            var renderer = Renderer(out Transform root);
            renderer.rootBone = root;
            renderer.localBounds = new Bounds(new Vector3(1f, 0f, 0f), new Vector3(2f, 4f, 6f));
            Assert.That(renderer.localBounds.size, Is.EqualTo(new Vector3(2f, 4f, 6f)));
            Bounds world = renderer.bounds;
            Near(new Vector3(1f, 2f, 2f), world.center, "center: root + rotated local center");
            Near(new Vector3(6f, 4f, 2f), world.size, "size: the AABB of the rotated box");
            root.position += Vector3.up;
            Near(new Vector3(1f, 3f, 2f), renderer.bounds.center, "the bounds follow the root bone");
            renderer.rootBone = null;
            Near(new Vector3(101f, 0f, 0f), renderer.bounds.center, "without a root bone: the renderer's own Transform");
            Near(new Vector3(2f, 4f, 6f), renderer.bounds.size, "size without a root bone");
        }

        [Test]
        public void CustomWorldBoundsWinOverLocalBoundsUntilReset()
        {
            var renderer = Renderer(out Transform root);
            renderer.rootBone = root;
            renderer.localBounds = new Bounds(Vector3.zero, Vector3.one);
            renderer.bounds = new Bounds(new Vector3(-5f, 0f, 0f), new Vector3(1f, 1f, 1f));
            root.position = Vector3.zero;
            Near(new Vector3(-5f, 0f, 0f), renderer.bounds.center, "custom world bounds no longer track the Transform");
            renderer.ResetBounds();
            Near(Vector3.zero, renderer.bounds.center, "back to the local bounds in the root bone's space");
            renderer.ResetLocalBounds();
            Assert.Throws<NotSupportedException>(() => { var _ = renderer.localBounds; }, "Unity's precomputed default is not modelled");
        }

        [Test]
        public void EncapsulateSetsTheBoxFromItsCornersAsUnityDoes()
        {
            var b = new Bounds(new Vector3(1f, 0f, 0f), new Vector3(2f, 2f, 2f));
            b.Encapsulate(new Bounds(new Vector3(5f, 0f, 0f), new Vector3(2f, 4f, 2f)));
            Assert.That(b.min, Is.EqualTo(new Vector3(0f, -2f, -1f)));
            Assert.That(b.max, Is.EqualTo(new Vector3(6f, 2f, 1f)));
            // Unity's SetMinMax: extents = (max - min) * 0.5, then center = min + extents (not (min + max) * 0.5).
            var r = new Bounds();
            Vector3 lo = new Vector3(0.1f, 0.1f, 0.1f), hi = new Vector3(0.7f, 1e7f, 3f);
            r.SetMinMax(lo, hi);
            Vector3 extents = (hi - lo) * 0.5f;
            Assert.That(r.extents, Is.EqualTo(extents));
            Assert.That(r.center, Is.EqualTo(lo + extents));
        }

        [Test]
        public void UnmodelledBoundsAreRefused()
        {
            var renderer = Renderer(out Transform root);
            Assert.That(renderer.updateWhenOffscreen, Is.False);
            Assert.Throws<NotSupportedException>(() => { var _ = renderer.bounds; }, "no custom bounds set");
            renderer.localBounds = new Bounds(Vector3.zero, Vector3.one);
            renderer.updateWhenOffscreen = true;
            Assert.Throws<NotSupportedException>(() => { var _ = renderer.localBounds; }, "per-frame skinned bounds");
            renderer.updateWhenOffscreen = false;
            renderer.rootBone = root;
            root.localScale = new Vector3(2f, 2f, 2f);
            Assert.Throws<NotSupportedException>(() => { var _ = renderer.bounds; }, "a scaled root bone");
            root.localScale = Vector3.one;
            Assert.DoesNotThrow(() => { var _ = renderer.bounds; });
            renderer.gameObject.SetActive(false);
            Assert.Throws<NotSupportedException>(() => { var _ = renderer.bounds; }, "an inactive GameObject");
        }
    }
}
