using System;
using System.Collections.Generic;

namespace UnityEngine
{
    /// <summary>Shim of UnityEngine.Bounds: an axis-aligned box.</summary>
    public struct Bounds
    {
        public Vector3 center;
        public Vector3 extents;

        public Bounds(Vector3 center, Vector3 size) { this.center = center; extents = size * 0.5f; }

        public Vector3 size { get => extents * 2f; set => extents = value * 0.5f; }
        public Vector3 min => center - extents;
        public Vector3 max => center + extents;

        public bool Intersects(Bounds other) =>
            min.x <= other.max.x && max.x >= other.min.x && min.y <= other.max.y && max.y >= other.min.y && min.z <= other.max.z && max.z >= other.min.z;

        public void Encapsulate(Vector3 point)
        {
            Vector3 lo = Vector3.Min(min, point), hi = Vector3.Max(max, point);
            center = (lo + hi) * 0.5f;
            extents = (hi - lo) * 0.5f;
        }
    }

    /// <summary>How a force is applied (UnityEngine.ForceMode).</summary>
    public enum ForceMode { Force = 0, Impulse = 1, VelocityChange = 2, Acceleration = 5 }

    /// <summary>Shim of UnityEngine.PhysicMaterial: friction and bounciness of a collider.</summary>
    public class PhysicMaterial : Object
    {
        public float staticFriction { get; set; } = 0.6f;
        public float dynamicFriction { get; set; } = 0.6f;
        public float bounciness { get; set; }
    }

    /// <summary>Shim of UnityEngine.Collider: registered with the Physics shim while enabled.</summary>
    public abstract class Collider : Component
    {
        bool m_Enabled = true;

        protected Collider() { Physics.s_Colliders.Add(this); }

        public bool enabled { get => m_Enabled; set => m_Enabled = value; }
        public bool isTrigger { get; set; }
        public PhysicMaterial sharedMaterial { get; set; }
        public Rigidbody attachedRigidbody
        {
            get
            {
                for (Transform t = transform; t != null; t = t.parent)
                {
                    var body = t.gameObject.GetComponent<Rigidbody>();
                    if (body != null) return body;
                }
                return null;
            }
        }

        /// <summary>World-space bounds of the collider.</summary>
        public abstract Bounds bounds { get; }

        internal override void OnDestroyInternal()
        {
            base.OnDestroyInternal();
            Physics.s_Colliders.Remove(this);
        }

        /// <summary>Bounds of a local box (center, half extents) under the collider's transform.</summary>
        protected Bounds LocalBox(Vector3 localCenter, Vector3 localHalfExtents)
        {
            var m = transform.localToWorldMatrix;
            var b = new Bounds(m.MultiplyPoint3x4(localCenter), Vector3.zero);
            for (int i = 0; i < 8; i++)
            {
                var corner = new Vector3((i & 1) == 0 ? -1f : 1f, (i & 2) == 0 ? -1f : 1f, (i & 4) == 0 ? -1f : 1f);
                b.Encapsulate(m.MultiplyPoint3x4(localCenter + Vector3.Scale(corner, localHalfExtents)));
            }
            return b;
        }
    }

    public class BoxCollider : Collider
    {
        public Vector3 center { get; set; }
        public Vector3 size { get; set; } = Vector3.one;
        public override Bounds bounds => LocalBox(center, size * 0.5f);
    }

    public class SphereCollider : Collider
    {
        public Vector3 center { get; set; }
        public float radius { get; set; } = 0.5f;
        public override Bounds bounds
        {
            get
            {
                Vector3 s = transform.lossyScale;
                float r = radius * Math.Max(Math.Abs(s.x), Math.Max(Math.Abs(s.y), Math.Abs(s.z)));
                return new Bounds(transform.TransformPoint(center), new Vector3(2f * r, 2f * r, 2f * r));
            }
        }
    }

    /// <summary>Shim of UnityEngine.CapsuleCollider: height includes the caps; direction 0, 1, 2 is the local X, Y, Z axis.</summary>
    public class CapsuleCollider : Collider
    {
        public Vector3 center { get; set; }
        public float radius { get; set; } = 0.5f;
        public float height { get; set; } = 2f;
        public int direction { get; set; } = 1;
        public override Bounds bounds
        {
            get
            {
                var half = new Vector3(radius, radius, radius);
                half[direction] = Math.Max(radius, height * 0.5f);
                return LocalBox(center, half);
            }
        }
    }

    public class MeshCollider : Collider
    {
        public Mesh sharedMesh { get; set; }
        public bool convex { get; set; }
        public override Bounds bounds
        {
            get
            {
                if (sharedMesh == null || sharedMesh.vertices.Length == 0) return new Bounds(transform.position, Vector3.zero);
                var m = transform.localToWorldMatrix;
                var b = new Bounds(m.MultiplyPoint3x4(sharedMesh.vertices[0]), Vector3.zero);
                foreach (var v in sharedMesh.vertices) b.Encapsulate(m.MultiplyPoint3x4(v));
                return b;
            }
        }
    }

    /// <summary>
    /// Shim of UnityEngine.Rigidbody: mass, velocities, and impulses that change them (AddForceAtPosition in Impulse or
    /// VelocityChange mode, with the torque about the center of mass for a solid sphere's inertia of the same mass).
    /// </summary>
    public class Rigidbody : Component
    {
        public float mass { get; set; } = 1f;
        public bool isKinematic { get; set; }
        public Vector3 velocity { get; set; }
        public Vector3 angularVelocity { get; set; }
        public Vector3 worldCenterOfMass => transform.position;
        public Vector3 inertiaTensor { get; set; } = new Vector3(0.4f, 0.4f, 0.4f);

        public Vector3 GetPointVelocity(Vector3 worldPoint) => velocity + Vector3.Cross(angularVelocity, worldPoint - worldCenterOfMass);

        public void AddForceAtPosition(Vector3 force, Vector3 position, ForceMode mode = ForceMode.Force)
        {
            if (isKinematic) return;
            AddForce(force, mode);
            AddTorque(Vector3.Cross(position - worldCenterOfMass, force), mode);
        }

        public void AddForce(Vector3 force, ForceMode mode = ForceMode.Force)
        {
            if (isKinematic) return;
            if (mode == ForceMode.Impulse) velocity += force / mass;
            else if (mode == ForceMode.VelocityChange) velocity += force;
            else throw new NotSupportedException("The Rigidbody shim applies impulses only (no physics step runs here)");
        }

        public void AddTorque(Vector3 torque, ForceMode mode = ForceMode.Force)
        {
            if (isKinematic) return;
            var inertia = inertiaTensor;
            if (mode == ForceMode.Impulse) angularVelocity += new Vector3(torque.x / inertia.x, torque.y / inertia.y, torque.z / inertia.z);
            else if (mode == ForceMode.VelocityChange) angularVelocity += torque;
            else throw new NotSupportedException("The Rigidbody shim applies impulses only (no physics step runs here)");
        }
    }

    /// <summary>
    /// Shim of UnityEngine.Physics: the registered colliders, and OverlapBox. The shim tests the query box's bounds against
    /// each enabled collider's bounds, so it may return a few more colliders than Unity's exact test (never fewer).
    /// </summary>
    public static class Physics
    {
        internal static readonly List<Collider> s_Colliders = new List<Collider>();

        public static Vector3 gravity { get; set; } = new Vector3(0f, -9.81f, 0f);
        public const int DefaultRaycastLayers = ~(1 << 2);
        public const int AllLayers = ~0;

        public static Collider[] OverlapBox(Vector3 center, Vector3 halfExtents, Quaternion orientation, int layerMask = AllLayers)
        {
            var query = new Bounds(center, Vector3.zero);
            for (int i = 0; i < 8; i++)
            {
                var corner = new Vector3((i & 1) == 0 ? -1f : 1f, (i & 2) == 0 ? -1f : 1f, (i & 4) == 0 ? -1f : 1f);
                query.Encapsulate(center + orientation * Vector3.Scale(corner, halfExtents));
            }
            var hits = new List<Collider>();
            foreach (var c in s_Colliders)
                if (c.enabled && !c.m_Destroyed && ((1 << c.gameObject.layer) & layerMask) != 0 && c.bounds.Intersects(query)) hits.Add(c);
            return hits.ToArray();
        }
    }
}
