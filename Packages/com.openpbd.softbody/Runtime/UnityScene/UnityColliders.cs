using System.Collections.Generic;
using OpenPbd.Collision;
using Unity.Mathematics;
using UnityEngine;

namespace OpenPbd.UnityScene
{
    /// <summary>
    /// Maps the scene's Unity colliders to the solver's <see cref="ColliderShape"/>s: BoxCollider (center, size, lossy
    /// scale, rotation), SphereCollider (radius times the largest absolute scale, as Unity does), CapsuleCollider
    /// (direction axis, height including the caps, radius times the larger of the other two scales), MeshCollider
    /// (sharedMesh with the lossy scale baked into its vertices), TerrainCollider (its TerrainData's heightmap as a height
    /// field at the transform's position, unrotated and unscaled as Unity places terrains). A Rigidbody's point velocity and
    /// angular velocity become the collider's kinematic motion; its PhysicMaterial gives the friction and restitution.
    /// </summary>
    public static class UnityColliders
    {
        /// <summary>Unity's default friction when a collider has no PhysicMaterial.</summary>
        public const float DefaultFriction = 0.6f;

        /// <summary>Whether TryConvert maps this kind of collider (Box, Sphere, Capsule, Mesh, Terrain).</summary>
        public static bool IsSupported(Collider c) => c is BoxCollider || c is SphereCollider || c is CapsuleCollider || c is MeshCollider || c is TerrainCollider;

        /// <summary>The enabled, non-trigger colliders overlapping <paramref name="region"/> on the layers of <paramref name="layerMask"/>.</summary>
        public static List<Collider> Gather(Bounds region, int layerMask)
        {
            var found = new List<Collider>();
            foreach (var c in Physics.OverlapBox(region.center, region.extents, Quaternion.identity, layerMask))
                if (c.enabled && !c.isTrigger && IsSupported(c))
                    found.Add(c);
            return found;
        }

        /// <summary>Whether the collider belongs to a dynamic (non-kinematic) Rigidbody that moves or turns: what a sleeping body near it wakes for.</summary>
        public static bool MovingDynamic(Collider c)
        {
            var body = c.attachedRigidbody;
            return body != null && !body.isKinematic && (!body.velocity.Equals(Vector3.zero) || !body.angularVelocity.Equals(Vector3.zero));
        }

        static float3 F(Vector3 v) => new float3(v.x, v.y, v.z);
        static quaternion Q(Quaternion q) => new quaternion(q.x, q.y, q.z, q.w);

        /// <summary>
        /// The shape of <paramref name="collider"/>; a MeshCollider's mesh is appended to <paramref name="meshes"/>. False for
        /// a TerrainCollider, which needs the overload with a height-field list.
        /// </summary>
        public static bool TryConvert(Collider collider, List<CollisionMesh> meshes, out ColliderShape shape) =>
            TryConvert(collider, meshes, null, out shape);

        /// <summary>
        /// The shape of <paramref name="collider"/>; a MeshCollider's mesh is appended to <paramref name="meshes"/> and a
        /// TerrainCollider's height field to <paramref name="heightFields"/> (the shape's MeshIndex is its index there). A
        /// terrain becomes <see cref="TerrainHeightField"/>'s field posed at the transform's position with no rotation.
        /// </summary>
        public static bool TryConvert(Collider collider, List<CollisionMesh> meshes, List<CollisionHeightField> heightFields, out ColliderShape shape)
        {
            var t = collider.transform;
            float3 scale = math.abs(F(t.lossyScale));
            quaternion rotation = Q(t.rotation);
            switch (collider)
            {
                case BoxCollider box:
                    shape = ColliderShape.Box(F(t.TransformPoint(box.center)), 0.5f * math.abs(F(box.size)) * scale, rotation);
                    break;
                case SphereCollider sphere:
                    shape = ColliderShape.Sphere(F(t.TransformPoint(sphere.center)), sphere.radius * math.cmax(scale));
                    break;
                case CapsuleCollider capsule:
                {
                    int axis = math.clamp(capsule.direction, 0, 2);
                    float radius = capsule.radius * math.max(scale[(axis + 1) % 3], scale[(axis + 2) % 3]);
                    float half = math.max(0f, 0.5f * capsule.height * scale[axis] - radius);
                    var local = new float3();
                    local[axis] = 1f;
                    float3 direction = math.rotate(rotation, local), center = F(t.TransformPoint(capsule.center));
                    shape = ColliderShape.Capsule(center - direction * half, center + direction * half, radius);
                    break;
                }
                case MeshCollider meshCollider when meshCollider.sharedMesh != null && meshCollider.sharedMesh.triangles.Length >= 3:
                {
                    var mesh = meshCollider.sharedMesh;
                    Vector3[] source = mesh.vertices; // one copy each: Unity's getters copy the whole array on every call
                    int[] indices = mesh.triangles;
                    float3 meshScale = F(t.lossyScale);
                    var vertices = new float3[source.Length];
                    for (int i = 0; i < vertices.Length; i++) vertices[i] = F(source[i]) * meshScale;
                    var triangles = new int3[indices.Length / 3];
                    for (int i = 0; i < triangles.Length; i++) triangles[i] = new int3(indices[3 * i], indices[3 * i + 1], indices[3 * i + 2]);
                    shape = ColliderShape.Mesh(meshes.Count, F(t.position), rotation);
                    meshes.Add(new CollisionMesh(vertices, triangles));
                    break;
                }
                case TerrainCollider terrain when heightFields != null && terrain.terrainData != null:
                    shape = ColliderShape.HeightField(heightFields.Count, F(t.position), quaternion.identity);
                    heightFields.Add(TerrainHeightField(terrain.terrainData));
                    break;
                default:
                    shape = default;
                    return false;
            }
            ApplyMaterialAndMotion(collider, ref shape);
            return true;
        }

        /// <summary>
        /// Gives <paramref name="shape"/> (posed in world space) the collider's PhysicMaterial friction and restitution, and the
        /// motion of its Rigidbody: the point velocity at the shape's position and the angular velocity.
        /// </summary>
        public static void ApplyMaterialAndMotion(Collider collider, ref ColliderShape shape)
        {
            var material = collider.sharedMaterial;
            shape.StaticFriction = material != null ? material.staticFriction : DefaultFriction;
            shape.DynamicFriction = material != null ? material.dynamicFriction : DefaultFriction;
            shape.Restitution = material != null ? math.saturate(material.bounciness) : 0f;
            var body = collider.attachedRigidbody;
            if (body != null)
            {
                shape.Velocity = F(body.GetPointVelocity(new Vector3(shape.Position.x, shape.Position.y, shape.Position.z)));
                shape.AngularVelocity = F(body.angularVelocity);
            }
        }

        /// <summary>
        /// The height field of a terrain: <c>heightmapResolution</c> samples per side from <c>GetHeights</c> (indexed [y, x],
        /// y along world z), spaced <c>size.x / (resolution - 1)</c> along x and <c>size.z / (resolution - 1)</c> along z, the
        /// 0..1 samples scaled by <c>size.y</c>: sample (x, y) is at terrain-local (x heightmapScale.x, h size.y,
        /// y heightmapScale.z). Holes, trees and details are not mapped (see the collisions manual).
        /// </summary>
        public static CollisionHeightField TerrainHeightField(TerrainData data)
        {
            if (data == null) throw new System.ArgumentNullException(nameof(data));
            int resolution = data.heightmapResolution;
            Vector3 size = data.size;
            return CollisionHeightField.FromGrid(data.GetHeights(0, 0, resolution, resolution), size.x / (resolution - 1), size.z / (resolution - 1), size.y);
        }

        /// <summary>
        /// Two-way coupling: applies the impulses the body gave each collider in the last frame (a solver with
        /// TwoWayCoupling) to the colliders' non-kinematic Rigidbodies, at the collider positions they were measured about:
        /// AddForceAtPosition adds the lever arm (position - worldCenterOfMass) x J, so with the angular impulses (about the
        /// collider position) the body gets the angular impulse about its center of mass. Unity applies both at its next
        /// physics step.
        /// </summary>
        public static void ApplyImpulses(CollisionSolver solver, IReadOnlyList<Collider> colliders)
        {
            var points = new float3[colliders.Count];
            for (int i = 0; i < points.Length && i < solver.Colliders.Length; i++) points[i] = (float3)(solver.FrameOrigin + (double3)solver.Colliders[i].Position);
            ApplyImpulses(solver, colliders, 0, points);
        }

        /// <summary>
        /// As above, for a solver whose collider <paramref name="first"/> + i is <paramref name="colliders"/>[i], each impulse
        /// applied at <paramref name="points"/>[i] (world): the collider's position at the start of the frame the impulses
        /// were gathered in, where its Rigidbody still is.
        /// </summary>
        public static void ApplyImpulses(CollisionSolver solver, IReadOnlyList<Collider> colliders, int first, IReadOnlyList<float3> points)
        {
            for (int i = 0; i < colliders.Count && first + i < solver.Colliders.Length; i++)
            {
                var body = colliders[i].attachedRigidbody;
                if (body == null || body.isKinematic) continue;
                int k = first + i;
                float3 j = solver.LinearImpulses[k], l = solver.AngularImpulses[k], at = points[i];
                body.AddForceAtPosition(new Vector3(j.x, j.y, j.z), new Vector3(at.x, at.y, at.z), ForceMode.Impulse);
                body.AddTorque(new Vector3(l.x, l.y, l.z), ForceMode.Impulse);
            }
        }
    }
}
