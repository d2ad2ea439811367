using NUnit.Framework;
using UnityEngine;
using M = Unity.Mathematics;

namespace OpenPbd.Shims.Tests
{
    /// <summary>Unity's left-handed rotation conventions, as its Scripting API documents them.</summary>
    public class QuaternionConventionTests
    {
        static void AreClose(Vector3 expected, Vector3 actual, float tol = 1e-5f)
        {
            Assert.That(actual.x, Is.EqualTo(expected.x).Within(tol), "x");
            Assert.That(actual.y, Is.EqualTo(expected.y).Within(tol), "y");
            Assert.That(actual.z, Is.EqualTo(expected.z).Within(tol), "z");
        }

        [Test] public void YawOf90TurnsForwardToRight() => AreClose(Vector3.right, Quaternion.AngleAxis(90f, Vector3.up) * Vector3.forward);
        [Test] public void PitchOf90TurnsForwardDown() => AreClose(Vector3.down, Quaternion.Euler(90f, 0f, 0f) * Vector3.forward);
        [Test] public void RollOf90TurnsUpToLeft() => AreClose(Vector3.left, Quaternion.Euler(0f, 0f, 90f) * Vector3.up);

        [Test]
        public void EulerAppliesZThenXThenY()
        {
            var composed = Quaternion.AngleAxis(30f, Vector3.up) * Quaternion.AngleAxis(40f, Vector3.right) * Quaternion.AngleAxis(50f, Vector3.forward);
            var v = new Vector3(0.3f, -0.2f, 0.9f);
            AreClose(composed * v, Quaternion.Euler(40f, 30f, 50f) * v);
        }

        [Test]
        public void ProductAppliesRightOperandFirst()
        {
            Quaternion a = Quaternion.AngleAxis(90f, Vector3.up), b = Quaternion.AngleAxis(90f, Vector3.right);
            // b first: forward -> down; then a (yaw) leaves down unchanged.
            AreClose(Vector3.down, (a * b) * Vector3.forward);
            // a first: forward -> right; then b (pitch about x) leaves right unchanged.
            AreClose(Vector3.right, (b * a) * Vector3.forward);
        }

        [Test]
        public void InverseUndoesRotation()
        {
            var q = Quaternion.Euler(10f, 70f, -35f);
            var v = new Vector3(1f, 2f, 3f);
            AreClose(v, Quaternion.Inverse(q) * (q * v), 1e-4f);
        }

        [Test]
        public void LookRotationPointsForwardAlongTheDirection()
        {
            var dir = new Vector3(1f, 1f, 0f).normalized;
            var q = Quaternion.LookRotation(dir, Vector3.up);
            AreClose(dir, q * Vector3.forward);
            Assert.That(Vector3.Dot(q * Vector3.up, Vector3.up), Is.GreaterThan(0f));
        }

        [Test]
        public void MathematicsQuaternionAgreesWithUnityEngineQuaternion()
        {
            var mq = M.quaternion.AxisAngle(M.math.normalize(new M.float3(1f, 2f, -1f)), 0.7f);
            var uq = Quaternion.AngleAxis(0.7f * Mathf.Rad2Deg, new Vector3(1f, 2f, -1f));
            var v = new M.float3(0.4f, -1.1f, 2f);
            M.float3 r = M.math.mul(mq, v);
            AreClose(uq * new Vector3(v.x, v.y, v.z), new Vector3(r.x, r.y, r.z), 1e-5f);
            M.float3 viaMatrix = M.math.mul(new M.float3x3(mq), v);
            AreClose(new Vector3(r.x, r.y, r.z), new Vector3(viaMatrix.x, viaMatrix.y, viaMatrix.z), 1e-5f);
        }

        [Test]
        public void MathematicsEulerDefaultOrderIsZxyLikeUnity()
        {
            var angles = new M.float3(0.3f, -0.6f, 1.1f);
            var mq = M.quaternion.Euler(angles);
            var uq = Quaternion.Euler(angles.x * Mathf.Rad2Deg, angles.y * Mathf.Rad2Deg, angles.z * Mathf.Rad2Deg);
            Assert.That(Mathf.Abs(mq.value.x * uq.x + mq.value.y * uq.y + mq.value.z * uq.z + mq.value.w * uq.w), Is.EqualTo(1f).Within(1e-5f));
        }

        [Test]
        public void MatrixToQuaternionRoundTrips()
        {
            var q = M.math.normalize(new M.quaternion(0.1f, -0.7f, 0.3f, -0.2f));
            var back = new M.quaternion(new M.float3x3(q));
            Assert.That(M.math.abs(M.math.dot(q, back)), Is.EqualTo(1f).Within(1e-5f));
        }
    }
}
