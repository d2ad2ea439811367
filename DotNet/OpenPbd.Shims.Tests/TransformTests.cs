using NUnit.Framework;
using UnityEngine;

namespace OpenPbd.Shims.Tests
{
    /// <summary>Transform hierarchy math: localToWorld = parent.localToWorld * TRS(local).</summary>
    public class TransformTests
    {
        static void AreClose(Vector3 expected, Vector3 actual, float tol = 1e-4f)
        {
            Assert.That((expected - actual).magnitude, Is.LessThan(tol), $"expected {expected}, got {actual}");
        }

        [Test]
        public void ChildPointIsScaledRotatedThenTranslatedByParent()
        {
            var parent = new GameObject("parent").transform;
            parent.position = new Vector3(1f, 2f, 3f);
            parent.rotation = Quaternion.AngleAxis(90f, Vector3.up);
            parent.localScale = new Vector3(2f, 2f, 2f);
            var child = new GameObject("child").transform;
            child.SetParent(parent, false);
            child.localPosition = new Vector3(0f, 0f, 1f);
            // forward (0,0,1) scaled by 2 -> (0,0,2), yawed 90 -> (2,0,0), translated -> (3,2,3)
            AreClose(new Vector3(3f, 2f, 3f), child.position);
            AreClose(new Vector3(3f, 2f, 3f), parent.TransformPoint(new Vector3(0f, 0f, 1f)));
        }

        [Test]
        public void InverseTransformPointUndoesTransformPoint()
        {
            var t = new GameObject().transform;
            t.position = new Vector3(-1f, 4f, 0.5f);
            t.rotation = Quaternion.Euler(20f, 130f, -40f);
            t.localScale = new Vector3(1f, 3f, 0.5f);
            var p = new Vector3(0.3f, -2f, 7f);
            AreClose(p, t.InverseTransformPoint(t.TransformPoint(p)));
            AreClose(p, t.worldToLocalMatrix.MultiplyPoint3x4(t.localToWorldMatrix.MultiplyPoint3x4(p)));
        }

        [Test]
        public void SetParentKeepsWorldPoseWhenAsked()
        {
            var parent = new GameObject().transform;
            parent.position = new Vector3(5f, 0f, 0f);
            parent.rotation = Quaternion.Euler(0f, 45f, 0f);
            var child = new GameObject().transform;
            child.position = new Vector3(1f, 1f, 1f);
            child.SetParent(parent, true);
            AreClose(new Vector3(1f, 1f, 1f), child.position);
            Assert.That(Quaternion.Angle(Quaternion.identity, child.rotation), Is.LessThan(1e-3f));
        }

        [Test]
        public void TransformDirectionIgnoresScaleAndTranslation()
        {
            var t = new GameObject().transform;
            t.position = new Vector3(9f, 9f, 9f);
            t.localScale = new Vector3(5f, 5f, 5f);
            t.rotation = Quaternion.AngleAxis(90f, Vector3.up);
            AreClose(Vector3.right, t.TransformDirection(Vector3.forward));
            AreClose(Vector3.right * 5f, t.TransformVector(Vector3.forward));
        }

        [Test]
        public void DestroyedObjectEqualsNull()
        {
            var go = new GameObject();
            Object.DestroyImmediate(go);
            Assert.That(go == null, Is.True);
            Assert.That((bool)go, Is.False);
        }
    }
}
