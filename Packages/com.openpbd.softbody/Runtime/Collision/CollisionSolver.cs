using System;
using System.Collections.Generic;
using OpenPbd.Dynamics;
using OpenPbd.Solver;
using Unity.Collections;
using Unity.Jobs;
using Unity.Mathematics;

namespace OpenPbd.Collision
{
    /// <summary>
    /// Collisions of a body's particles with colliders (<see cref="ContactConstraint"/>), added to a simulation with
    /// <see cref="SoftbodySimulation.AddConstraintSolver"/>. Once per frame the broad phase keeps only the colliders whose
    /// bounds (swept over their motion in the frame) overlap the body's swept bounds, and gathers the candidate contacts
    /// of each particle whose own swept bounds (plus radius and margin) overlap them; each iteration projects the
    /// candidates, and a velocity pass after each substep applies restitution. Kinematic colliders move by their Velocity
    /// and AngularVelocity during the frame and are advanced at its end; <see cref="SetCollider"/> re-poses one.
    /// Colliders are expressed in the frame whose world origin is <see cref="FrameOrigin"/> (the world itself by default);
    /// the broad phase re-expresses them in the body's local frame (<see cref="VerletParticleSystem.Origin"/>) whenever
    /// the two differ, so world colliders work with a body 10 km away and follow its re-centring.
    /// </summary>
    public sealed class CollisionSolver : IConstraintSolver, IFloatingOrigin, IDisposable
    {
        CollisionSettings m_Settings;
        MeshSet m_Meshes;
        HeightFieldSet m_HeightFields;
        readonly int m_MeshCount, m_HeightFieldCount;
        NativeArray<Contact> m_Contacts;
        int m_ContactCount;
        float3[] m_Lo = Array.Empty<float3>(), m_Hi = Array.Empty<float3>(); // per-particle swept bounds, reused every frame

        public CollisionSolver(IReadOnlyList<ColliderShape> colliders, CollisionSettings settings) : this(colliders, null, settings) { }

        /// <summary>Colliders, and the triangle meshes their Mesh colliders' MeshIndex refers to.</summary>
        public CollisionSolver(IReadOnlyList<ColliderShape> colliders, IReadOnlyList<CollisionMesh> meshes, CollisionSettings settings)
            : this(colliders, meshes, settings, double3.zero) { }

        /// <summary>As above, with the colliders expressed relative to <paramref name="frameOrigin"/> (world, m).</summary>
        public CollisionSolver(IReadOnlyList<ColliderShape> colliders, IReadOnlyList<CollisionMesh> meshes, CollisionSettings settings, double3 frameOrigin)
            : this(colliders, meshes, null, settings, frameOrigin) { }

        /// <summary>
        /// Colliders, the triangle meshes their Mesh colliders' MeshIndex refers to, and the height fields their HeightField
        /// colliders' MeshIndex refers to (either list may be null when no collider uses it).
        /// </summary>
        public CollisionSolver(IReadOnlyList<ColliderShape> colliders, IReadOnlyList<CollisionMesh> meshes, IReadOnlyList<CollisionHeightField> heightFields,
            CollisionSettings settings) : this(colliders, meshes, heightFields, settings, double3.zero) { }

        /// <summary>As above, with the colliders expressed relative to <paramref name="frameOrigin"/> (world, m).</summary>
        public CollisionSolver(IReadOnlyList<ColliderShape> colliders, IReadOnlyList<CollisionMesh> meshes, IReadOnlyList<CollisionHeightField> heightFields,
            CollisionSettings settings, double3 frameOrigin)
        {
            FrameOrigin = frameOrigin;
            if (colliders == null) throw new ArgumentNullException(nameof(colliders));
            settings.Validate();
            m_Settings = settings;
            m_MeshCount = meshes?.Count ?? 0;
            m_HeightFieldCount = heightFields?.Count ?? 0;
            for (int i = 0; i < colliders.Count; i++) Validate(colliders[i], $"colliders[{i}]");
            if (heightFields != null)
                for (int i = 0; i < heightFields.Count; i++)
                    if (heightFields[i] == null) throw new ArgumentException($"heightFields[{i}] is null", $"heightFields[{i}]");
            m_Meshes = MeshSet.Create(meshes ?? Array.Empty<CollisionMesh>());
            m_HeightFields = HeightFieldSet.Create(heightFields ?? Array.Empty<CollisionHeightField>());
            Colliders = new NativeArray<ColliderShape>(colliders.Count, Allocator.Persistent);
            for (int i = 0; i < colliders.Count; i++) Colliders[i] = colliders[i];
            LinearImpulses = new NativeArray<float3>(colliders.Count, Allocator.Persistent);
            AngularImpulses = new NativeArray<float3>(colliders.Count, Allocator.Persistent);
            m_Contacts = new NativeArray<Contact>(16, Allocator.Persistent);
        }

        /// <summary>The colliders' poses at the start of the next frame.</summary>
        public NativeArray<ColliderShape> Colliders;

        /// <summary>With TwoWayCoupling: the impulse (N s) and angular impulse about its Position that the body gave each collider in the last frame.</summary>
        public NativeArray<float3> LinearImpulses, AngularImpulses;

        public CollisionSettings Settings => m_Settings;

        /// <summary>Contact candidates gathered for the current frame.</summary>
        public int CandidateCount => m_ContactCount;

        /// <summary>
        /// Read-only view of the contact candidates gathered for the current frame (<see cref="CandidateCount"/> of them):
        /// each pairs a particle with a collider its swept bounds met. <see cref="Contact.Touching"/> holds only during a
        /// substep, so after a step it is false; the view is invalid once the solver gathers again or is disposed.
        /// </summary>
        public NativeArray<Contact>.ReadOnly Contacts => m_Contacts.GetSubArray(0, m_ContactCount).AsReadOnly();

        /// <summary>Colliders the last broad phase found near the body.</summary>
        public int ActiveColliderCount { get; private set; }

        /// <summary>World origin (m) of the frame <see cref="Colliders"/> are expressed in; after a frame, the body's Origin.</summary>
        public double3 FrameOrigin { get; private set; }

        /// <summary>Re-poses collider <paramref name="index"/> for the next frame (e.g. from a Unity transform), in <see cref="FrameOrigin"/>'s frame.</summary>
        public void SetCollider(int index, ColliderShape shape)
        {
            Check.Index(index, Colliders.Length, nameof(index));
            Validate(shape, nameof(shape));
            Colliders[index] = shape;
        }

        /// <summary>Throws ArgumentException naming the bad field; allocates nothing when the shape is valid (it runs every frame).</summary>
        void Validate(ColliderShape s, string name)
        {
            Check.Finite(s.Position, name, "Position");
            Check.Finite(s.Velocity, name, "Velocity");
            Check.Finite(s.AngularVelocity, name, "AngularVelocity");
            if (!math.all(math.isfinite(s.Rotation.value)) || math.abs(math.length(s.Rotation.value) - 1f) > 1e-3f)
                throw new ArgumentException($"{name}.Rotation must be a unit quaternion, got {s.Rotation}", name + ".Rotation");
            if (s.Type == ColliderType.Mesh && (uint)s.MeshIndex >= (uint)m_MeshCount) Check.Index(s.MeshIndex, m_MeshCount, name + ".MeshIndex");
            else if (s.Type == ColliderType.HeightField && (uint)s.MeshIndex >= (uint)m_HeightFieldCount)
                throw new ArgumentException($"{name}.MeshIndex of a HeightField must index the solver's {m_HeightFieldCount} height fields, in [0, {m_HeightFieldCount}), got {s.MeshIndex}", name + ".MeshIndex");
            else if (s.Type > ColliderType.HeightField) throw new ArgumentException($"{name}.Type is not a ColliderType, got {(int)s.Type}", name + ".Type");
            Check.NonNegative(s.Radius, name, "Radius");
            Check.NonNegative(s.HalfHeight, name, "HalfHeight");
            Check.Finite(s.HalfExtents, name, "HalfExtents");
            if (math.any(s.HalfExtents < 0f)) throw new ArgumentException($"{name}.HalfExtents must be >= 0, got {s.HalfExtents}", name + ".HalfExtents");
            Check.NonNegative(s.StaticFriction, name, "StaticFriction");
            Check.NonNegative(s.DynamicFriction, name, "DynamicFriction");
            if (!(s.Restitution >= 0f && s.Restitution <= 1f)) throw new ArgumentException($"{name}.Restitution must be in [0, 1], got {s.Restitution}", name + ".Restitution");
        }

        /// <summary>The broad phase (see the class summary). It reuses its buffers, so a steady state allocates nothing.</summary>
        public void BeginFrame(VerletParticleSystem system, float frameDt)
        {
            if (!FrameOrigin.Equals(system.Origin)) ExpressIn(system.Origin);
            for (int c = 0; c < LinearImpulses.Length; c++) { LinearImpulses[c] = float3.zero; AngularImpulses[c] = float3.zero; }
            int n = system.ParticleCount;
            if (m_Lo.Length < n)
            {
                m_Lo = new float3[n];
                m_Hi = new float3[n];
            }
            float3 bodyMin = float.PositiveInfinity, bodyMax = float.NegativeInfinity;
            for (int i = 0; i < n; i++)
            {
                float3 x = system.Positions[i], end = x + system.Velocities[i] * frameDt;
                float reach = (system.Radii[i] > 0f ? system.Radii[i] : m_Settings.DefaultRadius) + m_Settings.Margin;
                m_Lo[i] = math.min(x, end) - reach;
                m_Hi[i] = math.max(x, end) + reach;
                bodyMin = math.min(bodyMin, m_Lo[i]);
                bodyMax = math.max(bodyMax, m_Hi[i]);
            }
            int count = 0, active = 0;
            for (int c = 0; c < Colliders.Length; c++)
            {
                ColliderGeometry.Bounds(Colliders[c], m_Meshes, m_HeightFields, out float3 min0, out float3 max0);
                ColliderGeometry.Bounds(Colliders[c].At(frameDt), m_Meshes, m_HeightFields, out float3 min1, out float3 max1);
                float3 cMin = math.min(min0, min1), cMax = math.max(max0, max1);
                if (!Overlap(cMin, cMax, bodyMin, bodyMax)) continue;
                active++;
                for (int i = 0; i < n; i++)
                    if (system.InverseMasses[i] > 0f && Overlap(cMin, cMax, m_Lo[i], m_Hi[i]))
                    {
                        if (count == m_Contacts.Length) GrowContacts(count);
                        m_Contacts[count++] = new Contact { Particle = i, Collider = c };
                    }
            }
            ActiveColliderCount = active;
            m_ContactCount = count;
        }

        /// <summary>Floating origin: the colliders moved with the world by <paramref name="worldShift"/> (their frame did).</summary>
        public void ShiftOrigin(double3 worldShift) => FrameOrigin += worldShift;

        /// <summary>Moves every collider into the frame of world origin <paramref name="origin"/> (shapes are relative to their Position).</summary>
        void ExpressIn(double3 origin)
        {
            float3 shift = (float3)(FrameOrigin - origin);
            for (int c = 0; c < Colliders.Length; c++)
            {
                ColliderShape shape = Colliders[c];
                shape.Position += shift;
                Colliders[c] = shape;
            }
            FrameOrigin = origin;
        }

        /// <summary>Doubles the candidate buffer, keeping its first <paramref name="count"/> entries.</summary>
        void GrowContacts(int count)
        {
            var grown = new NativeArray<Contact>(math.max(16, 2 * m_Contacts.Length), Allocator.Persistent);
            NativeArray<Contact>.Copy(m_Contacts, 0, grown, 0, count);
            m_Contacts.Dispose();
            m_Contacts = grown;
        }

        static bool Overlap(float3 aMin, float3 aMax, float3 bMin, float3 bMax) => math.all(aMin <= bMax) && math.all(bMin <= aMax);

        ProjectContactsJob Job(VerletParticleSystem system, in SubstepContext context) => new ProjectContactsJob
        {
            Positions = system.Positions,
            Displacements = system.Displacements,
            Velocities = system.Velocities,
            InverseMasses = system.InverseMasses,
            Masses = system.Masses,
            Radii = system.Radii,
            Colliders = Colliders,
            Meshes = m_Meshes,
            HeightFields = m_HeightFields,
            Contacts = m_Contacts,
            LinearImpulses = LinearImpulses,
            AngularImpulses = AngularImpulses,
            ContactCount = m_ContactCount,
            Time = context.Time,
            H = context.H,
            Gravity = context.Gravity,
            DefaultRadius = m_Settings.DefaultRadius,
            MaxDepenetrationSpeed = m_Settings.MaxDepenetrationSpeed,
            TwoWay = m_Settings.TwoWayCoupling,
        };


        public JobHandle Schedule(VerletParticleSystem system, in SubstepContext context, JobHandle dependsOn) => Job(system, context).Schedule(dependsOn);

        public JobHandle ScheduleVelocityPass(VerletParticleSystem system, in SubstepContext context, JobHandle dependsOn) => new ContactVelocityJob
        {
            Positions = system.Positions,
            Velocities = system.Velocities,
            InverseMasses = system.InverseMasses,
            Colliders = Colliders,
            Contacts = m_Contacts,
            ContactCount = m_ContactCount,
            TimeAfter = context.Time + context.H,
            H = context.H,
            Gravity = math.length(context.Gravity),
        }.Schedule(dependsOn);

        public void EndFrame(VerletParticleSystem system, float frameDt)
        {
            for (int c = 0; c < Colliders.Length; c++) Colliders[c] = Colliders[c].At(frameDt);
        }

        public void Dispose()
        {
            if (Colliders.IsCreated) Colliders.Dispose();
            if (LinearImpulses.IsCreated) LinearImpulses.Dispose();
            if (AngularImpulses.IsCreated) AngularImpulses.Dispose();
            if (m_Contacts.IsCreated) m_Contacts.Dispose();
            m_Meshes.Dispose();
            m_HeightFields.Dispose();
        }
    }
}
