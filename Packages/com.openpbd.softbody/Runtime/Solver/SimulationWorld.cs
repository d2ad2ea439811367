using System;
using System.Collections.Generic;
using OpenPbd.Collision;
using OpenPbd.Dynamics;
using Unity.Collections;
using Unity.Jobs;
using Unity.Mathematics;

namespace OpenPbd.Solver
{
    /// <summary>One simulation stepped by a <see cref="SimulationWorld"/>, with what decides whom it collides with.</summary>
    public struct WorldMember
    {
        public SoftbodySimulation Simulation;

        /// <summary>The contact radius (m) of particles whose own radius is 0.</summary>
        public float DefaultRadius;

        /// <summary>The member's layer (0-31).</summary>
        public int Layer;

        /// <summary>The layers it collides with (bit i: layer i); two members collide when each one's layer is in the other's mask.</summary>
        public int CollisionMask;

        /// <summary>How fast (m/s) a particle overlapping another body's at a substep's start is pushed out (the smaller of a pair's).</summary>
        public float MaxDepenetrationSpeed;
    }

    /// <summary>
    /// Steps many simulations in one schedule: every member's substep jobs are scheduled before any is waited for, each
    /// member a chain of its own after no other's, so the members share the worker threads and the main thread waits
    /// once per step. Island by island, the members' frames are begun, their contact pairs gathered and their jobs
    /// scheduled and kicked (ScheduleBatchedJobs), so the workers start on the first islands while the main thread
    /// prepares the next; every frame is ended after the one wait. Members whose bounds, grown by the frame's motion, overlap form an island:
    /// they step with the same substeps (the largest any of them asks for) and, after each Gauss-Seidel iteration, their
    /// candidate particle pairs are separated (<see cref="BodyContactsJob"/>, <see cref="Constraints.ParticleContactConstraint"/>),
    /// the path for collisions between bodies in different systems. The pairs are gathered once per frame on the main
    /// thread, among the particles inside the other body's grown bounds: O(n_a n_b) for the overlapping parts.
    /// </summary>
    public sealed class SimulationWorld : IDisposable
    {
        /// <summary>A pair of members in contact this frame and the candidate particle pairs between them.</summary>
        sealed class BodyPair
        {
            public int A, B;
            public NativeArray<int2> Pairs;
            public int Count;
        }

        readonly List<BodyPair> m_Pairs = new List<BodyPair>();
        readonly List<BodyPair> m_PairPool = new List<BodyPair>();
        readonly List<int> m_Subset = new List<int>();
        readonly List<int2> m_Found = new List<int2>();
        readonly List<int2> m_Candidates = new List<int2>();
        int[] m_Order = new int[0];
        double[] m_LowX = new double[0];
        WorldBounds[] m_Bounds = new WorldBounds[0];
        float[] m_Speeds = new float[0];
        FrameStep[] m_Plans = new FrameStep[0];
        int[] m_Island = new int[0], m_Substeps = new int[0], m_Size = new int[0];
        JobHandle[] m_Handles = new JobHandle[0];
        readonly List<Exception> m_Failures = new List<Exception>();

        /// <summary>Pairs of members that were in contact in the last step.</summary>
        public int LastBodyPairs => m_Pairs.Count;

        /// <summary>
        /// The members (indices into the last step's list, A &lt; B) of the <paramref name="index"/>-th pair in contact in the
        /// last step, pairs in order of A then B: the order their contacts are projected in.
        /// </summary>
        public int2 LastBodyPair(int index)
        {
            Check.Index(index, m_Pairs.Count, nameof(index));
            return new int2(m_Pairs[index].A, m_Pairs[index].B);
        }

        /// <summary>Candidate particle pairs between members in the last step.</summary>
        public int LastContactPairs { get; private set; }

        /// <summary>
        /// Steps every member by <paramref name="dt"/> seconds (see the class summary) and writes each member's
        /// <see cref="FrameStep"/> to <paramref name="steps"/> (cleared first) in the members' order. A failure in one island
        /// (a member's BeginStep, its pairs or its scheduling: a bad collider, a job left holding an array) cancels that
        /// island's frames only; the others step, and once every frame ended the failure is rethrown (several: an
        /// <see cref="AggregateException"/> of them, in the order they happened: the islands' in order, then the ends of
        /// frames'). A cancelled member's step is left default
        /// (<see cref="FrameStep.Substeps"/> 0): when Step throws, those with substeps did step, including a member whose
        /// end of frame threw after its substeps were committed (a StickBroken handler, a solver's EndFrame).
        /// </summary>
        public void Step(IReadOnlyList<WorldMember> members, float dt, List<FrameStep> steps)
        {
            Check.Positive(dt, nameof(dt));
            int n = members.Count;
            steps.Clear();
            Grow(n);
            FindIslands(members, dt);
            LastContactPairs = 0;
            for (int k = 0; k < n; k++)
            {
                m_Handles[k] = default;
                steps.Add(default);
            }
            JobHandle all = default;
            m_Failures.Clear();
            for (int root = 0; root < n; root++)
            {
                if (m_Island[root] != root) continue; // begun and scheduled with its island's root
                try
                {
                    for (int k = root; k < IslandEnd(root, n); k++)
                        if (m_Island[k] == root) steps[k] = members[k].Simulation.BeginStep(dt, m_Substeps[root]);
                    GatherPairs(members, root);
                    all = JobHandle.CombineDependencies(all, m_Size[root] == 1 ? members[root].Simulation.ScheduleSubsteps(default) : ScheduleIsland(members, root));
                }
                catch (Exception e)
                {
                    m_Failures.Add(e);
                    CancelIsland(members, root, steps);
                    continue;
                }
                // The workers start on this island while the main thread prepares the next. Neither call throws in Unity; a
                // log handler the job system calls may, and the jobs were handed over all the same.
                try { JobHandle.ScheduleBatchedJobs(); }
                catch (Exception e) { m_Failures.Add(e); }
            }
            try { all.Complete(); }
            catch (Exception e) { m_Failures.Add(e); }
            EndAll(members, steps);
            if (m_Failures.Count == 1) System.Runtime.ExceptionServices.ExceptionDispatchInfo.Capture(m_Failures[0]).Throw();
            if (m_Failures.Count > 1) throw new AggregateException(m_Failures);
        }

        /// <summary>One past the last of the <paramref name="n"/> members that may be in the island of <paramref name="root"/> (its lowest member).</summary>
        int IslandEnd(int root, int n) => m_Size[root] == 1 ? root + 1 : n;

        /// <summary>The island of <paramref name="root"/> failed to begin or schedule: completes what it scheduled and cancels its frames.</summary>
        void CancelIsland(IReadOnlyList<WorldMember> members, int root, List<FrameStep> steps)
        {
            for (int k = root; k < IslandEnd(root, members.Count); k++)
            {
                if (m_Island[k] != root) continue;
                m_Handles[k].Complete(); // the contact jobs between members; each simulation completes its own
                members[k].Simulation.CancelStep();
                steps[k] = default;
            }
        }

        /// <summary>
        /// Ends every member's frame still begun, each one even when another throws, keeping the exceptions; a member whose
        /// end throws before its substeps are committed is cancelled (its step left default).
        /// </summary>
        void EndAll(IReadOnlyList<WorldMember> members, List<FrameStep> steps)
        {
            for (int k = 0; k < members.Count; k++)
            {
                var sim = members[k].Simulation;
                if (!sim.IsStepping) continue;
                try { sim.EndStep(); }
                catch (Exception e)
                {
                    m_Failures.Add(e);
                    if (!sim.IsStepping) continue; // it threw after its frame was committed: it stepped
                    sim.CancelStep();
                    steps[k] = default;
                }
            }
        }

        /// <summary>The island of <paramref name="root"/>: substep by substep, iteration by iteration, the contacts after each iteration.</summary>
        JobHandle ScheduleIsland(IReadOnlyList<WorldMember> members, int root)
        {
            int n = members.Count, substeps = members[root].Simulation.CurrentStep.Substeps, iterations = 0;
            for (int k = 0; k < n; k++)
                if (m_Island[k] == root) iterations = math.max(iterations, members[k].Simulation.Settings.Iterations);
            for (int s = 0; s < substeps; s++)
            {
                for (int k = 0; k < n; k++) if (m_Island[k] == root) m_Handles[k] = members[k].Simulation.SchedulePredict(m_Handles[k]);
                for (int it = 0; it < iterations; it++)
                {
                    for (int k = 0; k < n; k++)
                        if (m_Island[k] == root && it < members[k].Simulation.Settings.Iterations)
                            m_Handles[k] = members[k].Simulation.ScheduleIteration(m_Handles[k]);
                    foreach (var pair in m_Pairs)
                    {
                        if (m_Island[pair.A] != root || pair.Count == 0) continue;
                        JobHandle h = Contacts(members[pair.A], members[pair.B], pair).Schedule(JobHandle.CombineDependencies(m_Handles[pair.A], m_Handles[pair.B]));
                        m_Handles[pair.A] = m_Handles[pair.B] = h;
                    }
                }
                for (int k = 0; k < n; k++) if (m_Island[k] == root) m_Handles[k] = members[k].Simulation.ScheduleCommit(m_Handles[k]);
            }
            JobHandle all = default;
            for (int k = 0; k < n; k++) if (m_Island[k] == root) all = JobHandle.CombineDependencies(all, m_Handles[k]);
            return all;
        }

        static BodyContactsJob Contacts(in WorldMember a, in WorldMember b, BodyPair pair)
        {
            VerletParticleSystem sa = a.Simulation.System, sb = b.Simulation.System;
            return new BodyContactsJob
            {
                PositionsA = sa.Positions,
                PositionsB = sb.Positions,
                DisplacementsA = sa.Displacements,
                DisplacementsB = sb.Displacements,
                InverseMassesA = sa.InverseMasses,
                InverseMassesB = sb.InverseMasses,
                RadiiA = sa.Radii,
                RadiiB = sb.Radii,
                Pairs = pair.Pairs,
                PairCount = pair.Count,
                DefaultRadiusA = a.DefaultRadius,
                DefaultRadiusB = b.DefaultRadius,
                OffsetB = (float3)(sb.Origin - sa.Origin),
                MaxDepenetration = math.min(a.MaxDepenetrationSpeed, b.MaxDepenetrationSpeed) * a.Simulation.CurrentStep.H,
            };
        }

        void Grow(int n)
        {
            if (m_Bounds.Length >= n) return;
            Array.Resize(ref m_Bounds, n);
            Array.Resize(ref m_Speeds, n);
            Array.Resize(ref m_Plans, n);
            Array.Resize(ref m_Island, n);
            Array.Resize(ref m_Substeps, n);
            Array.Resize(ref m_Size, n);
            Array.Resize(ref m_Handles, n);
            Array.Resize(ref m_Order, n);
            Array.Resize(ref m_LowX, n);
        }

        static bool Collide(in WorldMember a, in WorldMember b) =>
            ((a.CollisionMask >> (b.Layer & 31)) & 1) != 0 && ((b.CollisionMask >> (a.Layer & 31)) & 1) != 0;

        /// <summary>Bounds and speeds, the pairs of members whose grown bounds overlap (<see cref="SweepAndPrune"/>), their islands (union-find) and each island's substeps.</summary>
        void FindIslands(IReadOnlyList<WorldMember> members, float dt)
        {
            int n = members.Count;
            foreach (var pair in m_Pairs) m_PairPool.Add(pair);
            m_Pairs.Clear();
            for (int k = 0; k < n; k++)
            {
                var system = members[k].Simulation.System;
                m_Bounds[k] = SleepPolicy.Bounds(system.Positions.AsReadOnly(), system.Radii.AsReadOnly(), members[k].DefaultRadius, system.Origin);
                m_Speeds[k] = SleepPolicy.MaxSpeed(system.Velocities.AsReadOnly());
                m_Plans[k] = SoftbodySimulation.Plan(dt, members[k].Simulation.Settings);
                m_Island[k] = k;
                m_Substeps[k] = 0;
                m_Size[k] = 0;
            }
            SweepAndPrune(members);
            foreach (int2 p in m_Candidates)
            {
                int a = p.x, b = p.y;
                float simulated = m_Plans[a].SimulatedDt;
                double margin = Margin(members[a], members[b], a, b, simulated);
                if (!(margin < double.PositiveInfinity) || !SleepPolicy.Near(m_Bounds[a], m_Bounds[b], margin)) continue;
                if (simulated != m_Plans[b].SimulatedDt || !Collide(members[a], members[b])) continue; // different frame lengths cannot step together
                m_Pairs.Add(RentPair(a, b));
                Union(a, b);
            }
            for (int k = 0; k < n; k++) m_Size[m_Island[k] = Find(k)]++;
            for (int k = 0; k < n; k++)
                m_Substeps[m_Island[k]] = math.max(m_Substeps[m_Island[k]], m_Plans[k].Substeps);
        }

        /// <summary>
        /// The pairs (a &lt; b, in order) whose bounds may meet within any pair's margin: members sorted by their bounds' low
        /// x, each swept against those starting before its high x plus the largest margin it can have with any other, and
        /// kept when their y and z ranges meet within it too. O(n log n + pairs sharing an x range) for bodies spread over
        /// the scene, where testing every pair is O(n^2); those that lie apart in y or z give no candidate.
        /// </summary>
        void SweepAndPrune(IReadOnlyList<WorldMember> members)
        {
            int n = members.Count;
            float fastest = 0f, radius = 0f, longest = 0f;
            for (int k = 0; k < n; k++)
            {
                m_Order[k] = k;
                m_LowX[k] = m_Bounds[k].Min.x;
                fastest = math.max(fastest, m_Speeds[k]);
                radius = math.max(radius, members[k].DefaultRadius);
                longest = math.max(longest, m_Plans[k].SimulatedDt);
            }
            Array.Sort(m_LowX, m_Order, 0, n);
            m_Candidates.Clear();
            for (int i = 0; i < n; i++)
            {
                int a = m_Order[i];
                float reach = (m_Speeds[a] + fastest) * longest + radius; // >= Margin(a, any b): float rounding is monotonic
                double slack = reach * 1.001 + 1e-6;                      // for Near's differently rounded comparison
                double end = m_Bounds[a].Max.x + slack;
                for (int j = i + 1; j < n && m_LowX[j] <= end; j++)
                {
                    int b = m_Order[j];
                    if (!SleepPolicy.Near(m_Bounds[a], m_Bounds[b], slack)) continue; // the exact test's, with slack >= its margin
                    m_Candidates.Add(new int2(math.min(a, b), math.max(a, b)));
                }
            }
            m_Candidates.Sort(s_PairOrder); // the order testing every pair gave: contacts are projected in it
        }

        sealed class PairOrder : IComparer<int2>
        {
            public int Compare(int2 p, int2 q) => p.x != q.x ? p.x.CompareTo(q.x) : p.y.CompareTo(q.y);
        }

        static readonly PairOrder s_PairOrder = new PairOrder();

        BodyPair RentPair(int a, int b)
        {
            BodyPair pair;
            if (m_PairPool.Count > 0) { pair = m_PairPool[m_PairPool.Count - 1]; m_PairPool.RemoveAt(m_PairPool.Count - 1); }
            else pair = new BodyPair();
            pair.A = a;
            pair.B = b;
            pair.Count = 0;
            return pair;
        }

        int Find(int k)
        {
            while (m_Island[k] != k) k = m_Island[k] = m_Island[m_Island[k]];
            return k;
        }

        void Union(int a, int b)
        {
            int ra = Find(a), rb = Find(b);
            if (ra != rb) m_Island[math.max(ra, rb)] = math.min(ra, rb);
        }

        /// <summary>For each pair of members in contact in the island of <paramref name="root"/>: the particle pairs closer than their radii plus the frame's motion.</summary>
        void GatherPairs(IReadOnlyList<WorldMember> members, int root)
        {
            foreach (var pair in m_Pairs)
            {
                if (m_Island[pair.A] != root) continue;
                WorldMember a = members[pair.A], b = members[pair.B];
                VerletParticleSystem sa = a.Simulation.System, sb = b.Simulation.System;
                float margin = Margin(a, b, pair.A, pair.B, a.Simulation.CurrentStep.SimulatedDt);
                float3 offset = (float3)(sb.Origin - sa.Origin);
                Inside(sb, b.DefaultRadius, m_Bounds[pair.A], margin);
                m_Found.Clear();
                for (int i = 0; i < sa.ParticleCount; i++)
                {
                    float3 pa = sa.Positions[i];
                    float ra = Radius(sa, i, a.DefaultRadius);
                    if (!Within(m_Bounds[pair.B], sa.Origin + (double3)pa, margin + ra)) continue;
                    foreach (int j in m_Subset)
                    {
                        float reach = ra + Radius(sb, j, b.DefaultRadius) + margin;
                        if (math.distancesq(pa, sb.Positions[j] + offset) < reach * reach) m_Found.Add(new int2(i, j));
                    }
                }
                if (!pair.Pairs.IsCreated || pair.Pairs.Length < m_Found.Count)
                {
                    if (pair.Pairs.IsCreated) pair.Pairs.Dispose();
                    pair.Pairs = new NativeArray<int2>(math.max(64, 2 * m_Found.Count), Allocator.Persistent);
                }
                for (int k = 0; k < m_Found.Count; k++) pair.Pairs[k] = m_Found[k];
                pair.Count = m_Found.Count;
                LastContactPairs += pair.Count;
            }
        }

        /// <summary>
        /// How far (m) two members' particles may close in during a frame of <paramref name="dt"/>: their fastest speeds at its
        /// start times dt, plus the larger default radius, for what the frame's forces and other contacts add.
        /// </summary>
        float Margin(in WorldMember a, in WorldMember b, int ia, int ib, float dt) =>
            (m_Speeds[ia] + m_Speeds[ib]) * dt + math.max(a.DefaultRadius, b.DefaultRadius);

        static float Radius(VerletParticleSystem system, int i, float defaultRadius) => system.Radii[i] > 0f ? system.Radii[i] : defaultRadius;

        /// <summary>Fills the subset with the particles of <paramref name="system"/> that reach into <paramref name="bounds"/> grown by <paramref name="margin"/>.</summary>
        void Inside(VerletParticleSystem system, float defaultRadius, in WorldBounds bounds, float margin)
        {
            m_Subset.Clear();
            for (int j = 0; j < system.ParticleCount; j++)
                if (Within(bounds, system.Origin + (double3)system.Positions[j], margin + Radius(system, j, defaultRadius))) m_Subset.Add(j);
        }

        static bool Within(in WorldBounds b, double3 p, double margin) =>
            p.x >= b.Min.x - margin && p.y >= b.Min.y - margin && p.z >= b.Min.z - margin &&
            p.x <= b.Max.x + margin && p.y <= b.Max.y + margin && p.z <= b.Max.z + margin;

        public void Dispose()
        {
            foreach (var pair in m_Pairs) if (pair.Pairs.IsCreated) pair.Pairs.Dispose();
            foreach (var pair in m_PairPool) if (pair.Pairs.IsCreated) pair.Pairs.Dispose();
            m_Pairs.Clear();
            m_PairPool.Clear();
        }
    }
}
