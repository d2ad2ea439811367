using System.Collections.Generic;
using OpenPbd.Dynamics;
using UnityEngine;

namespace OpenPbd.UnityScene
{
    /// <summary>
    /// The sleeping bodies' scene checks with one OverlapBox per group of nearby sleepers instead of one each. A group's
    /// query box holds its members' own query boxes (<see cref="SceneColliders.SleepQueryBox"/>) and its layer mask theirs,
    /// so every collider one of them would find is among what the group finds. Each step the group compares what it finds
    /// with what it found the step before: a collider that came, went, or whose transform, parent, bounds or layer changed,
    /// and one on a moving dynamic Rigidbody, is a change, and a member whose own box meets that collider's bounds, then or
    /// now, runs its own exact check (<see cref="SceneColliders.SceneChanged"/>) at once, as does one that joined or whose
    /// box changed. Those checks run right after the group's query, before any body's step or event handler, so what each
    /// one found and what the group found are the same scene; the answers are kept for the bodies' wake checks. A member no
    /// change reaches keeps its last check's answer: every change since the group's last query is in the comparison, so
    /// its colliders and their transforms are what they were at its last check, and it is still asleep without a query of
    /// its own. A body that wakes leaves its group (when it falls asleep again, or at the next query), so a frame it ran
    /// since is never taken for what the group saw.
    /// <para>
    /// A group whose query finds many more colliders than its members had in range (sleepers far apart with the scene
    /// between them) has its members check alone that step and splits in two along its box's longest axis; a group of one
    /// that still finds too many (a body among its own child colliders, which its own check leaves out) stops querying
    /// and its member checks alone each step, until the group changes. So a sparse scene comes back to about one query a
    /// sleeper, as without groups. A sleeper joins the group nearest to it, however far (an empty scene between costs
    /// nothing), whose box grows to hold it; a group's box is fitted to its members again when one leaves; groups do not
    /// merge, so a far sleeper joining a crowded group can leave it split in several. Not seen: a change of a collider's shape that
    /// keeps its transform and bounds (a MeshCollider given another mesh of the same bounds, terrain heights edited within
    /// its bounds), and a collider entering or leaving a sleeper's own hierarchy by a reparenting above its own parent,
    /// coming into that sleeper's range.
    /// </para>
    /// Main thread, no job; nothing is allocated once the groups and buffers have grown.
    /// </summary>
    sealed class SleeperGroups
    {
        /// <summary>What a collider the group found looked like: a difference in any field is a change.</summary>
        struct Seen
        {
            public Collider Collider;
            public Transform Parent;
            public Vector3 Position;
            public Quaternion Rotation;
            public Bounds Bounds;
            public int Layer;

            public bool SameAs(in Seen other) =>
                ReferenceEquals(Parent, other.Parent) && Position.Equals(other.Position) && Rotation.Equals(other.Rotation) &&
                Bounds.center.Equals(other.Bounds.center) && Bounds.extents.Equals(other.Bounds.extents) && Layer == other.Layer;
        }

        sealed class Member
        {
            public SceneColliders Scene;
            public VerletParticleSystem System;
            public float FrameDt;
            public Bounds Box;
            public int Mask;
            public Group Group;
            public int Stamp;
            public bool Joined;   // joined a group since its last own check
            public bool Changed;  // its answer: its own check found a change (it wakes)
            public int Answered;  // the step Changed is the answer of
        }

        sealed class Group
        {
            public readonly List<Member> Members = new List<Member>();
            public Bounds Box;
            public int Mask;
            public bool Fitted;                               // Box and Mask hold exactly the members'
            public bool Alone;                                // a group of one that found too much: its member checks alone
            public List<Seen> Found = new List<Seen>();       // what the last query found
            public bool FoundValid;                           // false: the last query was cut short, or none yet
            public List<Seen> Scratch = new List<Seen>();
        }

        readonly Dictionary<SceneColliders, Member> m_Members = new Dictionary<SceneColliders, Member>();
        readonly List<Group> m_Groups = new List<Group>();
        readonly Stack<Member> m_FreeMembers = new Stack<Member>();
        readonly Stack<Group> m_FreeGroups = new Stack<Group>();
        readonly List<SceneColliders> m_Gone = new List<SceneColliders>();
        readonly Dictionary<Collider, int> m_LastIndex = new Dictionary<Collider, int>();
        readonly List<Bounds> m_Changed = new List<Bounds>();
        Collider[] m_Buffer = new Collider[64];
        int m_Stamp;
        bool m_Open;

        /// <summary>Queries the last <see cref="Query"/> made: one per group that queried, plus one per member that checked alone.</summary>
        public int LastQueries { get; private set; }

        /// <summary>Groups after the last <see cref="Query"/>.</summary>
        public int GroupCount => m_Groups.Count;

        /// <summary>Opens a step: the sleepers <see cref="Add"/>ed until <see cref="Query"/> are this step's members.</summary>
        public void BeginStep()
        {
            m_Stamp++;
            m_Open = false;
            LastQueries = 0;
        }

        /// <summary>A sleeping body of this step, whose scene check will be asked for at <paramref name="frameDt"/>.</summary>
        public void Add(SceneColliders scene, VerletParticleSystem system, float frameDt)
        {
            if (!scene.SleepQueryBox(system, frameDt, out var centre, out var half)) return; // no particle: nothing to query
            var box = new Bounds(centre, half * 2f);
            int mask = scene.LayerMask;
            if (m_Members.TryGetValue(scene, out var member))
            {
                bool same = member.Box.center.Equals(box.center) && member.Box.extents.Equals(box.extents) && member.Mask == mask;
                if (!same) Leave(member); // another box (a longer dt, a frame, the origin) or mask: placed again
                member.System = system;
                member.FrameDt = frameDt;
                member.Stamp = m_Stamp;
                if (same) return;
            }
            else
            {
                member = m_FreeMembers.Count > 0 ? m_FreeMembers.Pop() : new Member();
                member.Scene = scene;
                member.System = system;
                member.FrameDt = frameDt;
                member.Stamp = m_Stamp;
                m_Members.Add(scene, member);
            }
            member.Box = box;
            member.Mask = mask;
            Join(member, Nearest(box));
        }

        /// <summary>
        /// Drops the bodies not added this step (woken, disabled, destroyed), queries each group once and runs the own check of
        /// each member a change reached. After it, <see cref="SceneChanged"/> answers for each member until <see cref="EndStep"/>.
        /// </summary>
        public void Query()
        {
            m_Gone.Clear();
            foreach (var pair in m_Members) if (pair.Value.Stamp != m_Stamp) m_Gone.Add(pair.Key);
            foreach (var scene in m_Gone) Remove(scene);
            m_Open = true; // before the checks: a failure among them leaves the rest to their own checks
            for (int g = m_Groups.Count - 1; g >= 0; g--) // splits append: each new group queries from the next step
                QueryGroup(m_Groups[g]);
        }

        /// <summary>Forgets <paramref name="scene"/>'s body (disabled or destroyed).</summary>
        public void Remove(SceneColliders scene)
        {
            if (!m_Members.TryGetValue(scene, out var member)) return;
            m_Members.Remove(scene);
            Leave(member);
            member.Scene = null;
            member.System = null;
            m_FreeMembers.Push(member);
        }

        /// <summary>
        /// The sleeper's scene check (<see cref="SceneColliders.SceneChanged"/>) in this step: the answer of its own check in
        /// <see cref="Query"/>, or false without one while no change reached it. Outside a step, and for a body not added (or
        /// one whose group's query failed), its own check now.
        /// </summary>
        public bool SceneChanged(SceneColliders scene, VerletParticleSystem system, float frameDt)
        {
            if (m_Open && m_Members.TryGetValue(scene, out var member) && member.Answered == m_Stamp) return member.Changed;
            return scene.SceneChanged(system, frameDt);
        }

        /// <summary>Closes the step: <see cref="SceneChanged"/> is each body's own check until the next <see cref="Query"/>.</summary>
        public void EndStep() => m_Open = false;

        /// <summary>Forgets every member and group (the scene's last body left).</summary>
        public void Clear()
        {
            m_Gone.Clear();
            m_Gone.AddRange(m_Members.Keys);
            foreach (var scene in m_Gone) Remove(scene);
            m_Open = false;
        }

        void QueryGroup(Group group)
        {
            if (!group.Fitted) Fit(group);
            if (group.Alone)
            {
                CheckAlone(group.Members[0]);
                return;
            }
            int inRange = 0;
            foreach (var member in group.Members) inRange += member.Scene.Colliders.Count;
            int budget = 16 + 2 * inRange;
            if (m_Buffer.Length <= budget) m_Buffer = new Collider[System.Math.Max(budget + 1, m_Buffer.Length * 2)];
            Bounds box = Hair(group.Box); // float rounding of the union's centre and extents loses none of a member's box
            int n = Physics.OverlapBoxNonAlloc(box.center, box.extents, m_Buffer, Quaternion.identity, group.Mask, QueryTriggerInteraction.Ignore);
            LastQueries++;
            if (n > budget)
            {
                // Far more than its members have in range: each checks alone this step, and the group splits for the next.
                System.Array.Clear(m_Buffer, 0, n);
                group.FoundValid = false;
                foreach (var member in group.Members) CheckAlone(member);
                if (group.Members.Count == 1) group.Alone = true;
                else Split(group);
                return;
            }
            var now = group.Scratch;
            now.Clear();
            for (int i = 0; i < n; i++)
            {
                var c = m_Buffer[i];
                m_Buffer[i] = null;
                var t = c.transform;
                now.Add(new Seen { Collider = c, Parent = t.parent, Position = t.position, Rotation = t.rotation, Bounds = c.bounds, Layer = c.gameObject.layer });
            }
            Changes(group, now);
            bool valid = group.FoundValid;
            group.Scratch = group.Found;
            group.Found = now;
            group.FoundValid = false; // until every member the changes reached has checked: a check that throws leaves the rest to the next step
            foreach (var member in group.Members)
            {
                if (!valid || member.Joined || member.Changed || Reached(Hair(member.Box))) CheckAlone(member);
                else member.Answered = m_Stamp; // still its last check's answer: nothing changed
            }
            group.FoundValid = true;
        }

        /// <summary>The member's own exact check, now; its answer is this step's.</summary>
        void CheckAlone(Member member)
        {
            LastQueries++;
            member.Changed = true; // should the check throw, the body checks again next step
            member.Joined = false;
            member.Changed = member.Scene.SceneChanged(member.System, member.FrameDt);
            member.Answered = m_Stamp;
        }

        /// <summary>The bounds, then and now, of every collider that changed between the group's last query and <paramref name="now"/>, into m_Changed.</summary>
        void Changes(Group group, List<Seen> now)
        {
            m_Changed.Clear();
            m_LastIndex.Clear();
            var last = group.Found;
            for (int i = 0; i < last.Count; i++) m_LastIndex[last[i].Collider] = i;
            for (int i = 0; i < now.Count; i++)
            {
                Seen s = now[i];
                bool moving = UnityColliders.MovingDynamic(s.Collider);
                if (m_LastIndex.TryGetValue(s.Collider, out int k))
                {
                    m_LastIndex.Remove(s.Collider);
                    if (s.SameAs(last[k]) && !moving) continue;
                    m_Changed.Add(last[k].Bounds);
                }
                m_Changed.Add(s.Bounds); // came, changed, or moves
            }
            foreach (var gone in m_LastIndex.Values) m_Changed.Add(last[gone].Bounds);
            m_LastIndex.Clear();
        }

        bool Reached(Bounds box)
        {
            for (int i = 0; i < m_Changed.Count; i++) if (m_Changed[i].Intersects(box)) return true;
            return false;
        }

        /// <summary>
        /// The group whose box is closest to <paramref name="box"/> (the first one it meets), or a new one when there is none.
        /// However far: an empty scene between costs nothing, and a full one makes the group split.
        /// </summary>
        Group Nearest(Bounds box)
        {
            Group best = null;
            float bestGap = float.PositiveInfinity;
            foreach (var group in m_Groups)
            {
                float gap = Gap(group.Box, box);
                if (gap < bestGap) { best = group; bestGap = gap; }
            }
            if (best != null) return best;
            best = RentGroup();
            m_Groups.Add(best);
            return best;
        }

        Group RentGroup() => m_FreeGroups.Count > 0 ? m_FreeGroups.Pop() : new Group();

        /// <summary>The squared distance between two boxes (0 when they meet).</summary>
        static float Gap(Bounds a, Bounds b)
        {
            Vector3 d = Vector3.Max(Vector3.zero, Vector3.Max(a.min - b.max, b.min - a.max));
            return d.x * d.x + d.y * d.y + d.z * d.z;
        }

        void Join(Member member, Group group)
        {
            member.Group = group;
            member.Joined = true;
            group.Members.Add(member);
            group.Alone = false;
            if (group.Members.Count == 1) { group.Box = member.Box; group.Mask = member.Mask; }
            else { group.Box.Encapsulate(member.Box); group.Mask |= member.Mask; }
        }

        void Leave(Member member)
        {
            var group = member.Group;
            member.Group = null;
            if (group == null) return;
            group.Members.Remove(member);
            group.Fitted = false;
            group.Alone = false;
            if (group.Members.Count > 0) return;
            m_Groups.Remove(group);
            group.Found.Clear();
            group.Scratch.Clear();
            group.FoundValid = false;
            m_FreeGroups.Push(group);
        }

        static void Fit(Group group)
        {
            group.Box = group.Members[0].Box;
            group.Mask = group.Members[0].Mask;
            for (int i = 1; i < group.Members.Count; i++)
            {
                group.Box.Encapsulate(group.Members[i].Box);
                group.Mask |= group.Members[i].Mask;
            }
            group.Fitted = true;
        }

        /// <summary>Moves the members on the far side of the median along the group's longest axis into a new group.</summary>
        void Split(Group group)
        {
            var members = group.Members;
            Vector3 size = group.Box.size;
            int axis = size.x >= size.y && size.x >= size.z ? 0 : size.y >= size.z ? 1 : 2;
            members.Sort(s_ByCentre[axis]);
            var half = RentGroup();
            for (int i = members.Count / 2; i < members.Count; i++)
            {
                members[i].Group = half;
                half.Members.Add(members[i]);
            }
            members.RemoveRange(members.Count / 2, members.Count - members.Count / 2);
            group.Fitted = false;
            half.Fitted = false;
            m_Groups.Add(half);
        }

        static readonly System.Comparison<Member>[] s_ByCentre =
        {
            (a, b) => a.Box.center.x.CompareTo(b.Box.center.x),
            (a, b) => a.Box.center.y.CompareTo(b.Box.center.y),
            (a, b) => a.Box.center.z.CompareTo(b.Box.center.z),
        };

        /// <summary><paramref name="box"/> grown by a few float ulps of its coordinates: ties at its faces count as meeting it.</summary>
        static Bounds Hair(Bounds box)
        {
            float scale = 1f + MaxAbs(box.center) + MaxAbs(box.extents);
            box.extents += Vector3.one * (1e-6f * scale);
            return box;
        }

        static float MaxAbs(Vector3 v) => Mathf.Max(Mathf.Abs(v.x), Mathf.Max(Mathf.Abs(v.y), Mathf.Abs(v.z)));
    }
}
