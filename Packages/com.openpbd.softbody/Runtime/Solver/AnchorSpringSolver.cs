using System;
using OpenPbd.Constraints;
using OpenPbd.Dynamics;
using Unity.Burst;
using Unity.Collections;
using Unity.Jobs;
using Unity.Mathematics;

namespace OpenPbd.Solver
{
    /// <summary>
    /// The soft pins of a body (<see cref="AnchorSpring"/>, <see cref="AnchorSpringConstraint"/>), projected once per
    /// iteration after the sticks. Springs are added, moved and removed between frames by id (ids stay valid until
    /// their spring is removed); anchors follow the system's frame when it is re-centred, and move with the world on a
    /// floating-origin shift. Add it with <see cref="SoftbodySimulation.AddConstraintSolver"/>.
    /// </summary>
    public sealed class AnchorSpringSolver : IConstraintSolver, IIdleSolver, IFloatingOrigin, IDisposable
    {
        NativeArray<AnchorSpring> m_Springs;
        NativeArray<float3> m_Lambdas;
        NativeArray<float> m_SubstepTime; // the substep the multipliers belong to: they restart at each substep
        int m_Count;
        double3 m_FrameOrigin;
        int[] m_IdOfSlot;
        readonly System.Collections.Generic.Dictionary<int, int> m_SlotOfId = new System.Collections.Generic.Dictionary<int, int>();
        int m_NextId;

        /// <summary>Soft pins for <paramref name="system"/>, whose frame their anchors are expressed in.</summary>
        public AnchorSpringSolver(VerletParticleSystem system, int capacity = 4)
        {
            if (system == null) throw new ArgumentNullException(nameof(system));
            m_FrameOrigin = system.Origin;
            m_IdOfSlot = new int[math.max(1, capacity)];
            m_Springs = new NativeArray<AnchorSpring>(math.max(1, capacity), Allocator.Persistent);
            m_Lambdas = new NativeArray<float3>(m_Springs.Length, Allocator.Persistent);
            m_SubstepTime = new NativeArray<float>(1, Allocator.Persistent);
            m_SubstepTime[0] = float.NaN;
        }

        public int Count => m_Count;

        /// <summary>The spring of id <paramref name="id"/>.</summary>
        public AnchorSpring this[int id] => m_Springs[Slot(id)];

        /// <summary>Whether a spring of id <paramref name="id"/> exists.</summary>
        public bool Contains(int id) => m_SlotOfId.ContainsKey(id);

        int Slot(int id) => m_SlotOfId.TryGetValue(id, out int slot) ? slot : throw new ArgumentException($"no spring has id {id}", nameof(id));

        /// <summary>Adds a spring pulling <paramref name="particle"/> toward <paramref name="anchor"/> (system frame); returns its id.</summary>
        public int Add(int particle, float3 anchor, float compliance, float damping)
        {
            if (particle < 0) throw new ArgumentException($"particle must be >= 0, got {particle}", nameof(particle));
            Check.Finite(anchor, nameof(anchor));
            Check.NonNegative(compliance, nameof(compliance));
            Check.NonNegative(damping, nameof(damping));
            if (m_Count == m_Springs.Length) Grow();
            m_Springs[m_Count] = new AnchorSpring { Particle = particle, Anchor = anchor, Compliance = compliance, Damping = damping };
            int id = m_NextId++;
            m_IdOfSlot[m_Count] = id;
            m_SlotOfId[id] = m_Count++;
            return id;
        }

        /// <summary>Moves spring <paramref name="id"/>'s anchor (system frame).</summary>
        public void SetAnchor(int id, float3 anchor)
        {
            Check.Finite(anchor, nameof(anchor));
            int slot = Slot(id);
            var s = m_Springs[slot];
            s.Anchor = anchor;
            m_Springs[slot] = s;
        }

        /// <summary>Removes spring <paramref name="id"/>; the other springs keep their ids.</summary>
        public void Remove(int id)
        {
            int slot = Slot(id), last = m_Count - 1;
            m_Springs[slot] = m_Springs[last];
            m_IdOfSlot[slot] = m_IdOfSlot[last];
            m_SlotOfId[m_IdOfSlot[slot]] = slot;
            m_SlotOfId.Remove(id);
            m_Count--;
        }

        /// <summary>Floating origin: the anchors moved with the world (their frame did).</summary>
        public void ShiftOrigin(double3 worldShift) => m_FrameOrigin += worldShift;

        void Grow()
        {
            var springs = new NativeArray<AnchorSpring>(m_Springs.Length * 2, Allocator.Persistent);
            NativeArray<AnchorSpring>.Copy(m_Springs, 0, springs, 0, m_Count);
            m_Springs.Dispose();
            m_Springs = springs;
            m_Lambdas.Dispose();
            m_Lambdas = new NativeArray<float3>(springs.Length, Allocator.Persistent);
            Array.Resize(ref m_IdOfSlot, springs.Length);
        }

        public void BeginFrame(VerletParticleSystem system, float frameDt)
        {
            for (int i = 0; i < m_Count; i++) Check.Index(m_Springs[i].Particle, system.ParticleCount, "spring particle");
            if (!m_FrameOrigin.Equals(system.Origin))
            {
                float3 shift = (float3)(m_FrameOrigin - system.Origin); // the system was re-centred: re-express the anchors
                for (int i = 0; i < m_Count; i++)
                {
                    var s = m_Springs[i];
                    s.Anchor += shift;
                    m_Springs[i] = s;
                }
            }
            m_FrameOrigin = system.Origin;
            m_SubstepTime[0] = float.NaN; // substep times restart each frame: the first substep clears the multipliers
        }

        ProjectAnchorSpringsJob Job(VerletParticleSystem system, in SubstepContext context) => new ProjectAnchorSpringsJob
        {
            Positions = system.Positions,
            Displacements = system.Displacements,
            InverseMasses = system.InverseMasses,
            Springs = m_Springs,
            Lambdas = m_Lambdas,
            SubstepTime = m_SubstepTime,
            Count = m_Count,
            Time = context.Time,
            InvH = context.InvH,
        };

        /// <summary>No spring: nothing to project.</summary>
        public bool IsIdle => m_Count == 0;

        public JobHandle Schedule(VerletParticleSystem system, in SubstepContext context, JobHandle dependsOn) =>
            m_Count > 0 ? Job(system, context).Schedule(dependsOn) : dependsOn;

        public JobHandle ScheduleVelocityPass(VerletParticleSystem system, in SubstepContext context, JobHandle dependsOn) => dependsOn;

        public void EndFrame(VerletParticleSystem system, float frameDt) { }

        public void Dispose()
        {
            m_Springs.Dispose();
            m_Lambdas.Dispose();
            m_SubstepTime.Dispose();
        }
    }

    /// <summary>Projects every soft pin once (forwards to <see cref="AnchorSpringConstraint.DeltaLambda"/>).</summary>
    [BurstCompile(FloatMode = FloatMode.Deterministic)]
    public struct ProjectAnchorSpringsJob : IJob
    {
        [ReadOnly] public NativeArray<float3> Positions;
        public NativeArray<float3> Displacements;
        [ReadOnly] public NativeArray<float> InverseMasses;
        [ReadOnly] public NativeArray<AnchorSpring> Springs;
        public NativeArray<float3> Lambdas;
        public NativeArray<float> SubstepTime;
        public int Count;
        public float Time;
        public float InvH;

        public void Execute()
        {
            if (SubstepTime[0] != Time)
            {
                for (int i = 0; i < Count; i++) Lambdas[i] = float3.zero;
                SubstepTime[0] = Time;
            }
            for (int i = 0; i < Count; i++)
            {
                AnchorSpring s = Springs[i];
                float w = InverseMasses[s.Particle];
                float3 dl = AnchorSpringConstraint.DeltaLambda(Positions[s.Particle], Displacements[s.Particle], s.Anchor, w, s.Compliance, s.Damping, InvH, Lambdas[i]);
                Displacements[s.Particle] += w * dl;
                Lambdas[i] += dl;
            }
        }
    }
}
