using System;
using System.Collections.Generic;
using OpenPbd.Collision;
using OpenPbd.Dynamics;
using OpenPbd.Solver;
using Unity.Jobs;
using Unity.Mathematics;
using UnityEngine;

namespace OpenPbd.UnityScene
{
    /// <summary>
    /// The live link between a body and the scene's Unity colliders, as a constraint solver of its simulation. Before every
    /// frame it finds the enabled, non-trigger colliders on <see cref="LayerMask"/> whose bounds meet the body's bounds
    /// (grown by how far it can move in the frame): Box, Sphere, Capsule, Mesh and Terrain colliders, except those under
    /// <see cref="IgnoredRoot"/> (the body's own). Colliders added, removed, moved or animated at runtime are seen at the
    /// next step; poses go to the collision solver in the body's local frame. As PhysX treats them: a dynamic Rigidbody's
    /// collider moves with the body's point velocity; a kinematic Rigidbody's (MovePosition, animation) with the velocity
    /// of its pose change since the last frame; a collider with no Rigidbody is static, and moving its transform
    /// teleports it. When the set of colliders changes, the <see cref="CollisionSolver"/> is rebuilt, reusing the triangle
    /// meshes and height fields already baked for the colliders that stay (a change of state; the steady state allocates
    /// nothing), and with two-way coupling the contact impulses go to the dynamic Rigidbodies after the frame
    /// (<see cref="ApplyImpulses"/>) at the colliders' start-of-frame positions.
    /// </summary>
    public sealed class SceneColliders : IConstraintSolver, IIdleSolver, IFloatingOrigin, IDisposable
    {
        /// <summary>What a collider's pose was at the start of the last frame (world), for velocities and impulses.</summary>
        struct Pose
        {
            public float3 Position;
            public quaternion Rotation;
        }

        Collider[] m_Found = new Collider[16];
        int m_FoundCount;
        readonly List<Collider> m_Colliders = new List<Collider>();
        readonly HashSet<Collider> m_Current = new HashSet<Collider>();
        readonly List<CollisionMesh> m_Scratch = new List<CollisionMesh>();
        readonly Dictionary<Collider, (CollisionMesh mesh, CollisionHeightField field, Vector3 scale)> m_Baked =
            new Dictionary<Collider, (CollisionMesh, CollisionHeightField, Vector3)>();
        Pose[] m_Previous = new Pose[0];
        float3[] m_FramePositions = new float3[0];
        Vector3[] m_TransformPositions = new Vector3[0]; // each collider's transform at the last frame, for SceneChanged
        Quaternion[] m_TransformRotations = new Quaternion[0];
        CollisionSolver m_Solver;
        CollisionSettings m_Settings;
        readonly ColliderShape[] m_Fixed;
        float3 m_BoxLo, m_BoxHi;             // the last swept box (SweepBox)
        float m_SleepBoxDt = float.NaN;      // the longest dt SceneChanged swept its box over, NaN after a frame or ForgetSleepBox

        /// <param name="settings">The collision settings (radius, margin, two-way coupling).</param>
        /// <param name="fixedColliders">Colliders the graph itself brought (world space), always present.</param>
        public SceneColliders(CollisionSettings settings, IReadOnlyList<ColliderShape> fixedColliders = null)
        {
            settings.Validate();
            m_Settings = settings;
            m_Fixed = fixedColliders == null ? new ColliderShape[0] : new List<ColliderShape>(fixedColliders).ToArray();
        }

        /// <summary>The layers searched.</summary>
        public int LayerMask { get; set; } = UnityEngine.Physics.DefaultRaycastLayers;

        /// <summary>Colliders under this Transform (the body's own GameObject) are never collided with.</summary>
        public Transform IgnoredRoot { get; set; }

        /// <summary>The Unity colliders of the last frame, in the order of <see cref="Solver"/>'s colliders after the fixed ones.</summary>
        public IReadOnlyList<Collider> Colliders => m_Colliders;

        /// <summary>The collision solver of the current set, or null while no collider is near.</summary>
        public CollisionSolver Solver => m_Solver;

        /// <summary>Frames that ran a collision pass (a collider was in range): work counted, for tests.</summary>
        public int CollisionFrames { get; private set; }

        /// <summary>Times the collision solver was rebuilt because the set of colliders changed.</summary>
        public int Rebuilds { get; private set; }

        public CollisionSettings Settings
        {
            get => m_Settings;
            set
            {
                value.Validate();
                m_Settings = value;
                m_SleepBoxDt = float.NaN; // the swept box grows by the default radius
                m_Solver?.Dispose();
                m_Solver = null;
                m_Colliders.Clear();
                m_Current.Clear();
            }
        }

        public void BeginFrame(VerletParticleSystem system, float frameDt)
        {
            m_SleepBoxDt = float.NaN; // the frame moves the particles
            SweepBox(system, frameDt);
            Gather(system.Origin);
            bool changed = m_FoundCount != m_Colliders.Count;
            for (int i = 0; !changed && i < m_FoundCount; i++) changed = !m_Current.Contains(m_Found[i]);
            if (changed || m_Solver == null && (m_FoundCount > 0 || m_Fixed.Length > 0)) Rebuild();
            if (m_Solver == null) return; // no collider in range: no collision pass this frame
            CollisionFrames++;
            PoseColliders(frameDt);
            m_Solver.BeginFrame(system, frameDt);
        }

        /// <summary>The swept box: the particles' bounds (this system's frame) swept over a frame of <paramref name="frameDt"/>, grown by their radii.</summary>
        void SweepBox(VerletParticleSystem system, float frameDt)
        {
            float3 lo = float.PositiveInfinity, hi = float.NegativeInfinity;
            for (int i = 0; i < system.ParticleCount; i++)
            {
                float3 x = system.Positions[i], end = x + system.Velocities[i] * frameDt;
                float r = math.max(system.Radii[i], m_Settings.DefaultRadius);
                SleepPolicy.Grow(ref lo, ref hi, math.min(x, end) - r, math.max(x, end) + r);
            }
            m_BoxLo = lo;
            m_BoxHi = hi;
        }

        /// <summary>The colliders meeting the swept box (<see cref="SweepBox"/>, plus margin and radius) of a body whose frame is at <paramref name="origin"/>.</summary>
        void Gather(double3 origin)
        {
            m_FoundCount = 0;
            if (!QueryBox(origin, out var c, out var e)) return; // no particle
            while (true)
            {
                int n = UnityEngine.Physics.OverlapBoxNonAlloc(c, e, m_Found, Quaternion.identity, LayerMask, QueryTriggerInteraction.Ignore);
                if (n < m_Found.Length) { m_FoundCount = Keep(n); return; }
                m_Found = new Collider[m_Found.Length * 2]; // full: there may be more
            }
        }

        /// <summary>The world box <see cref="Gather"/> queries: the swept box grown by margin and radius (false with no particle).</summary>
        bool QueryBox(double3 origin, out Vector3 centre, out Vector3 halfExtents)
        {
            float3 lo = m_BoxLo, hi = m_BoxHi;
            double3 c = origin + (double3)((lo + hi) * 0.5f);
            float3 half = (hi - lo) * 0.5f + m_Settings.Margin + m_Settings.DefaultRadius;
            centre = new Vector3((float)c.x, (float)c.y, (float)c.z);
            halfExtents = new Vector3(half.x, half.y, half.z);
            return math.all(lo <= hi);
        }

        /// <summary>Keeps the enabled colliders the solver can map that are not the body's own (compacting); returns how many.</summary>
        int Keep(int n)
        {
            int kept = 0;
            for (int i = 0; i < n; i++)
            {
                var c = m_Found[i];
                if (c.enabled && !c.isTrigger && UnityColliders.IsSupported(c) && (IgnoredRoot == null || !c.transform.IsChildOf(IgnoredRoot)))
                    m_Found[kept++] = c;
            }
            for (int i = kept; i < n; i++) m_Found[i] = null;
            return kept;
        }

        void Rebuild()
        {
            var previous = new Dictionary<Collider, Pose>();
            for (int i = 0; i < m_Colliders.Count; i++) previous[m_Colliders[i]] = m_Previous[i];
            m_Solver?.Dispose();
            m_Solver = null;
            m_Colliders.Clear();
            m_Current.Clear();
            var shapes = new List<ColliderShape>(m_Fixed);
            var meshes = new List<CollisionMesh>();
            var fields = new List<CollisionHeightField>();
            for (int i = 0; i < m_FoundCount; i++)
            {
                if (!Convert(m_Found[i], meshes, fields, out var shape)) continue;
                m_Colliders.Add(m_Found[i]);
                m_Current.Add(m_Found[i]);
                shapes.Add(shape);
            }
            foreach (var gone in new List<Collider>(m_Baked.Keys)) if (!m_Current.Contains(gone)) m_Baked.Remove(gone);
            Rebuilds++;
            if (shapes.Count == 0) return;
            m_Solver = new CollisionSolver(shapes, meshes, fields, m_Settings, double3.zero); // world poses, re-expressed by the solver
            m_Previous = new Pose[m_Colliders.Count];
            m_FramePositions = new float3[m_Colliders.Count];
            m_TransformPositions = new Vector3[m_Colliders.Count];
            m_TransformRotations = new Quaternion[m_Colliders.Count];
            for (int i = 0; i < m_Colliders.Count; i++)
                m_Previous[i] = previous.TryGetValue(m_Colliders[i], out var pose) ? pose : WorldPose(m_Colliders[i], shapes[m_Fixed.Length + i]);
        }

        /// <summary>The collider's shape (world), with its mesh or height field baked once and reused while its scale holds.</summary>
        bool Convert(Collider collider, List<CollisionMesh> meshes, List<CollisionHeightField> fields, out ColliderShape shape)
        {
            bool baked = collider is MeshCollider || collider is TerrainCollider;
            if (baked && m_Baked.TryGetValue(collider, out var cached) && cached.scale == collider.transform.lossyScale)
            {
                var t = collider.transform;
                if (cached.mesh != null)
                {
                    shape = ColliderShape.Mesh(meshes.Count, ToFloat3(t.position), ToQuaternion(t.rotation));
                    meshes.Add(cached.mesh);
                }
                else
                {
                    shape = ColliderShape.HeightField(fields.Count, ToFloat3(t.position), quaternion.identity);
                    fields.Add(cached.field);
                }
                UnityColliders.ApplyMaterialAndMotion(collider, ref shape);
                return true;
            }
            int m = meshes.Count, f = fields.Count;
            if (!UnityColliders.TryConvert(collider, meshes, fields, out shape)) return false;
            if (baked) m_Baked[collider] = (meshes.Count > m ? meshes[m] : null, fields.Count > f ? fields[f] : null, collider.transform.lossyScale);
            return true;
        }

        static Pose WorldPose(Collider collider, ColliderShape worldShape) =>
            new Pose { Position = worldShape.Position, Rotation = ToQuaternion(collider.transform.rotation) };

        /// <summary>Each Unity collider's current pose and velocity, in the solver's frame.</summary>
        void PoseColliders(float frameDt)
        {
            double3 frame = m_Solver.FrameOrigin;
            for (int i = 0; i < m_Colliders.Count; i++)
            {
                Collider collider = m_Colliders[i];
                var t = collider.transform;
                int slot = m_Fixed.Length + i;
                ColliderShape shape;
                if (collider is MeshCollider || collider is TerrainCollider) // their geometry was baked at the rebuild: only the pose moves
                {
                    shape = m_Solver.Colliders[slot];
                    shape.Position = ToFloat3(t.position);
                    if (collider is MeshCollider) shape.Rotation = ToQuaternion(t.rotation);
                    UnityColliders.ApplyMaterialAndMotion(collider, ref shape);
                }
                else
                {
                    m_Scratch.Clear();
                    UnityColliders.TryConvert(collider, m_Scratch, out shape);
                }
                var now = WorldPose(collider, shape); // the shape's own centre, which a rotating offset collider sweeps
                var body = collider.attachedRigidbody;
                if (body == null)
                {
                    shape.Velocity = float3.zero; // static: a moved transform is a teleport, as in PhysX
                    shape.AngularVelocity = float3.zero;
                }
                else if (body.isKinematic)
                {
                    shape.Velocity = frameDt > 0f ? (now.Position - m_Previous[i].Position) / frameDt : float3.zero;
                    shape.AngularVelocity = frameDt > 0f ? AngularVelocity(m_Previous[i].Rotation, now.Rotation, frameDt) : float3.zero;
                }
                m_Previous[i] = now;
                m_FramePositions[i] = now.Position;
                m_TransformPositions[i] = t.position;
                m_TransformRotations[i] = t.rotation;
                shape.Position = (float3)((double3)shape.Position - frame);
                m_Solver.SetCollider(slot, shape);
            }
        }

        /// <summary>
        /// The body fell asleep (or was changed while asleep): <see cref="SceneChanged"/> computes its swept box again. Between
        /// this call (or a frame) and the next, <see cref="SceneChanged"/> takes the particles as unchanged, as a sleeping body's are.
        /// </summary>
        public void ForgetSleepBox() => m_SleepBoxDt = float.NaN;

        /// <summary>For a sleeping body: the world box <see cref="SceneChanged"/> queries at <paramref name="frameDt"/> (false with no particle).</summary>
        internal bool SleepQueryBox(VerletParticleSystem system, float frameDt, out Vector3 centre, out Vector3 halfExtents)
        {
            EnsureSleepBox(system, frameDt);
            return QueryBox(system.Origin, out centre, out halfExtents);
        }

        /// <summary>A sleeping body's particles do not move: its box is swept over the longest dt asked for since its last frame.</summary>
        void EnsureSleepBox(VerletParticleSystem system, float frameDt)
        {
            Check.NonNegative(frameDt, nameof(frameDt));
            Check.Finite(frameDt, nameof(frameDt));
            if (frameDt <= m_SleepBoxDt) return; // the box of a longer dt holds this one's (false while NaN)
            SweepBox(system, frameDt);
            m_SleepBoxDt = frameDt;
        }

        /// <summary>
        /// For a sleeping body (which runs no frame): whether the scene around it changed since its last frame. True when a
        /// collider came into range (the particles' bounds swept over <paramref name="frameDt"/>, or over the longest dt
        /// asked for since the last frame, grown by margin and radius) or left it, was
        /// enabled or disabled, when one in range was moved or turned (its transform differs, exactly, from the last
        /// frame's), or belongs to a dynamic Rigidbody that moves. Main-thread queries only (one OverlapBox); no job. Throws
        /// for a negative or infinite <paramref name="frameDt"/>.
        /// </summary>
        public bool SceneChanged(VerletParticleSystem system, float frameDt)
        {
            EnsureSleepBox(system, frameDt);
            Gather(system.Origin);
            if (m_FoundCount != m_Colliders.Count) return true;
            for (int i = 0; i < m_FoundCount; i++) if (!m_Current.Contains(m_Found[i])) return true;
            if (m_Solver == null) return false;
            for (int i = 0; i < m_Colliders.Count; i++)
            {
                var t = m_Colliders[i].transform;
                if (!t.position.Equals(m_TransformPositions[i]) || !t.rotation.Equals(m_TransformRotations[i])) return true;
                if (UnityColliders.MovingDynamic(m_Colliders[i])) return true;
            }
            return false;
        }

        /// <summary>The angular velocity (rad/s) turning <paramref name="from"/> into <paramref name="to"/> in <paramref name="dt"/>.</summary>
        public static float3 AngularVelocity(quaternion from, quaternion to, float dt)
        {
            quaternion d = math.mul(to, math.inverse(from));
            if (d.value.w < 0f) d.value = -d.value;
            float s = math.length(d.value.xyz);
            if (s < 1e-9f) return float3.zero;
            float angle = 2f * math.atan2(s, d.value.w);
            return d.value.xyz / s * (angle / dt);
        }

        /// <summary>Two-way coupling: the last frame's contact impulses to the dynamic Rigidbodies, at the colliders' start-of-frame positions.</summary>
        public void ApplyImpulses()
        {
            if (m_Solver == null || !m_Settings.TwoWayCoupling) return;
            UnityColliders.ApplyImpulses(m_Solver, m_Colliders, m_Fixed.Length, m_FramePositions);
        }

        /// <summary>No collider in range this frame (after BeginFrame): no collision pass.</summary>
        public bool IsIdle => m_Solver == null;

        public JobHandle Schedule(VerletParticleSystem system, in SubstepContext context, JobHandle dependsOn) =>
            m_Solver != null ? m_Solver.Schedule(system, context, dependsOn) : dependsOn;

        public JobHandle ScheduleVelocityPass(VerletParticleSystem system, in SubstepContext context, JobHandle dependsOn) =>
            m_Solver != null ? m_Solver.ScheduleVelocityPass(system, context, dependsOn) : dependsOn;

        public void EndFrame(VerletParticleSystem system, float frameDt) => m_Solver?.EndFrame(system, frameDt);

        /// <summary>Floating origin: the colliders, their remembered poses and the graph's own colliders moved with the world.</summary>
        public void ShiftOrigin(double3 worldShift)
        {
            m_Solver?.ShiftOrigin(worldShift);
            float3 shift = (float3)worldShift;
            for (int i = 0; i < m_Previous.Length; i++) m_Previous[i].Position += shift;
            var worldShift3 = new Vector3(shift.x, shift.y, shift.z);
            for (int i = 0; i < m_TransformPositions.Length; i++) m_TransformPositions[i] += worldShift3;
            for (int i = 0; i < m_Fixed.Length; i++) m_Fixed[i].Position += shift;
        }

        public void Dispose()
        {
            m_Solver?.Dispose();
            m_Solver = null;
            m_Colliders.Clear();
            m_Current.Clear();
            m_Baked.Clear();
        }

        static float3 ToFloat3(Vector3 v) => new float3(v.x, v.y, v.z);
        static quaternion ToQuaternion(Quaternion q) => new quaternion(q.x, q.y, q.z, q.w);
    }
}
