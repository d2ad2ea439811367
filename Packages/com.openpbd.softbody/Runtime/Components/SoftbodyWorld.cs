using System.Collections.Generic;
using OpenPbd.Solver;
using OpenPbd.UnityScene;
using UnityEngine;

namespace OpenPbd.Components
{
    /// <summary>
    /// The scene's soft bodies, stepped together: a static registry of every enabled <see cref="Softbody"/>, created on
    /// demand. In each fixed step (or frame, for <see cref="SoftbodyUpdateMode.Update"/>) the first body's FixedUpdate
    /// (Update) steps every body of that update mode at once through one <see cref="SimulationWorld"/>: each body's
    /// main-thread checks (rebuilds, sleeping, level of detail), then every awake body's jobs scheduled before any is
    /// waited for, so the bodies share the worker threads and the main thread waits once; bodies whose bounds meet
    /// collide with each other there (each one's layer in the other's collision layers). Sleeping and frozen bodies
    /// schedule nothing; the sleepers' scene checks share one OverlapBox per group of nearby sleepers (SleeperGroups).
    /// </summary>
    public static class SoftbodyWorld
    {
        static readonly List<Softbody> s_Bodies = new List<Softbody>();
        static readonly List<Softbody> s_Due = new List<Softbody>();
        static readonly List<Softbody> s_Snapshot = new List<Softbody>();
        static readonly List<WorldMember> s_Members = new List<WorldMember>();
        static readonly List<FrameStep> s_Steps = new List<FrameStep>();
        static readonly System.Diagnostics.Stopwatch s_Timer = new System.Diagnostics.Stopwatch();
        static SimulationWorld s_World;
        static readonly SleeperGroups[] s_Sleepers = { new SleeperGroups(), new SleeperGroups() }; // per update mode
        static double s_LastFixedTime = double.NaN;
        static int s_LastFrame = -1;

        /// <summary>
        /// Whether bodies are stepped together (default). Off: each body steps alone in its own FixedUpdate or Update and
        /// waits for its own jobs, and bodies in different systems do not collide.
        /// </summary>
        public static bool Enabled { get; set; } = true;

        /// <summary>Every enabled body, in the order they were enabled.</summary>
        public static IReadOnlyList<Softbody> Bodies => s_Bodies;

        /// <summary>Bodies whose jobs the last <see cref="Step"/> scheduled (awake and not frozen).</summary>
        public static int LastSteppedBodies { get; private set; }

        /// <summary>
        /// OverlapBox queries the sleeping bodies' scene checks made in the last <see cref="Step"/>: one per group of nearby
        /// sleepers, plus one for each sleeper a change in the scene reached (see the manual's sleeping section).
        /// </summary>
        public static int LastSleeperQueries { get; private set; }

        /// <summary>Groups the sleeping bodies of the last <see cref="Step"/>'s update mode share a query in.</summary>
        public static int LastSleeperGroups { get; private set; }

        /// <summary>Pairs of bodies in contact in the last <see cref="Step"/>.</summary>
        public static int LastBodyPairs => s_World?.LastBodyPairs ?? 0;

        /// <summary>Candidate particle pairs between bodies in the last <see cref="Step"/>.</summary>
        public static int LastContactPairs => s_World?.LastContactPairs ?? 0;

        static readonly List<Softbody> s_Awake = new List<Softbody>();

        /// <summary>
        /// The enabled bodies that are not asleep, in no set order: what a sleeping body checks for contact each step, so
        /// that sleepers cost nothing per other sleeper (<see cref="Softbody.AwakeSlot"/> is each one's index here).
        /// </summary>
        internal static List<Softbody> AwakeBodies => s_Awake;

        internal static void Register(Softbody body)
        {
            s_Bodies.Add(body);
            body.Registered = true;
            SleepChanged(body);
        }

        /// <summary>Keeps <see cref="AwakeBodies"/> true after <paramref name="body"/> was registered, woke, fell asleep or left.</summary>
        internal static void SleepChanged(Softbody body)
        {
            bool awake = body.Registered && !body.IsSleeping;
            if (awake == (body.AwakeSlot >= 0)) return;
            if (awake)
            {
                body.AwakeSlot = s_Awake.Count;
                s_Awake.Add(body);
                return;
            }
            Softbody last = s_Awake[s_Awake.Count - 1];
            s_Awake[body.AwakeSlot] = last;
            last.AwakeSlot = body.AwakeSlot;
            s_Awake.RemoveAt(s_Awake.Count - 1);
            body.AwakeSlot = -1;
        }

        /// <summary>
        /// The last body gone frees the world's native buffers and forgets the last step's time, so that a new play session
        /// (with domain reload off, statics survive it) or a new scene whose clock starts again steps at its first fixed step.
        /// </summary>
        internal static void Unregister(Softbody body)
        {
            s_Bodies.Remove(body);
            body.Registered = false;
            SleepChanged(body);
            ForgetSleeper(body.SceneColliders);
            if (s_Bodies.Count > 0) return;
            s_LastFixedTime = double.NaN;
            s_LastFrame = -1;
            foreach (var sleepers in s_Sleepers) sleepers.Clear();
            if (s_World == null) return;
            s_World.Dispose();
            s_World = null;
        }

        /// <summary>
        /// A sleeping body's scene check: skipped while this step's query of its group of nearby sleepers shows nothing near
        /// it changed, its own <see cref="SceneColliders.SceneChanged"/> otherwise (and outside <see cref="Step"/>).
        /// </summary>
        internal static bool SleeperSceneChanged(Softbody body, float dt)
        {
            var sleepers = Sleepers(body.settings.updateMode);
            return sleepers != null ? sleepers.SceneChanged(body.SceneColliders, body.Simulation.System, dt) : body.SceneColliders.SceneChanged(body.Simulation.System, dt);
        }

        /// <summary>A body left or was released: its sleeper groups forget its scene check (null: nothing).</summary>
        internal static void ForgetSleeper(SceneColliders scene)
        {
            if (scene == null) return;
            foreach (var sleepers in s_Sleepers) sleepers.Remove(scene);
        }

        /// <summary>Whether <paramref name="body"/> is stepped by a <see cref="Step"/> of <paramref name="mode"/>: alive, enabled, in that update mode.</summary>
        static bool SteppedIn(Softbody body, SoftbodyUpdateMode mode) => body != null && body.isActiveAndEnabled && body.settings.updateMode == mode;

        static SleeperGroups Sleepers(SoftbodyUpdateMode mode) =>
            mode == SoftbodyUpdateMode.FixedUpdate ? s_Sleepers[0] : mode == SoftbodyUpdateMode.Update ? s_Sleepers[1] : null;

        /// <summary>A body's FixedUpdate or Update: the first call of the fixed step (frame) steps every body of its update mode.</summary>
        internal static void StepDue(Softbody caller, float dt)
        {
            if (!Enabled)
            {
                caller.Step(dt);
                return;
            }
            SoftbodyUpdateMode mode = caller.settings.updateMode;
            if (mode == SoftbodyUpdateMode.FixedUpdate)
            {
                if (Time.fixedTimeAsDouble.Equals(s_LastFixedTime)) return;
                s_LastFixedTime = Time.fixedTimeAsDouble;
            }
            else
            {
                if (Time.frameCount == s_LastFrame) return;
                s_LastFrame = Time.frameCount;
            }
            Step(mode, dt);
        }

        /// <summary>
        /// Steps every enabled body whose update mode is <paramref name="mode"/> by <paramref name="dt"/> seconds, together
        /// (see the class summary). The component calls it; call it yourself only with the bodies' update method not
        /// running. Does nothing for dt &lt;= 0; throws for an infinite dt or a mode that is not a SoftbodyUpdateMode. A
        /// body's failure (a rebuild, a failure to schedule its jobs: <see cref="Solver.SimulationWorld.Step"/>, an event
        /// handler) is logged, and the other bodies step and end their frames.
        /// </summary>
        public static void Step(SoftbodyUpdateMode mode, float dt)
        {
            LastSteppedBodies = 0;
            if (!(dt > 0f)) return;
            if (float.IsPositiveInfinity(dt)) throw new System.ArgumentException($"SoftbodyWorld: dt must be finite, got {dt}", nameof(dt));
            var sleepers = Sleepers(mode) ?? throw new System.ArgumentOutOfRangeException(nameof(mode), mode, "SoftbodyWorld: not a SoftbodyUpdateMode");
            s_Snapshot.Clear();
            s_Snapshot.AddRange(s_Bodies); // a rebuild's events may enable or disable bodies
            s_Due.Clear();
            s_Members.Clear();
            sleepers.BeginStep();
            foreach (var body in s_Snapshot)
            {
                if (!SteppedIn(body, mode) || !body.IsSleeping || !body.IsBuilt) continue;
                try { sleepers.Add(body.SceneColliders, body.Simulation.System, dt); }
                catch (System.Exception e) { Debug.LogException(e, body); } // not in a group: it checks alone
            }
            try { sleepers.Query(); }
            catch (System.Exception e) { Debug.LogException(e); } // the sleepers not yet answered check alone
            foreach (var body in s_Snapshot)
            {
                if (!SteppedIn(body, mode)) continue;
                try
                {
                    if (body.BeginStep(dt)) s_Due.Add(body);
                }
                catch (System.Exception e) { Debug.LogException(e, body); } // one body's failure skips that body only
            }
            sleepers.EndStep();
            LastSleeperQueries = sleepers.LastQueries;
            LastSleeperGroups = sleepers.GroupCount;
            s_Snapshot.Clear();
            for (int k = s_Due.Count - 1; k >= 0; k--) // a later body's rebuild events may have disabled an earlier one
                if (!(s_Due[k].isActiveAndEnabled && s_Due[k].IsBuilt)) s_Due.RemoveAt(k);
            foreach (var body in s_Due) s_Members.Add(body.WorldMember);
            LastSteppedBodies = s_Due.Count;
            if (s_Due.Count == 0) return;
            s_World ??= new SimulationWorld();
            s_Timer.Restart();
            s_Steps.Clear();
            System.Exception failed = null;
            try { s_World.Step(s_Members, dt, s_Steps); }
            catch (System.Exception e) { failed = e; } // an island's failure: the others stepped and end below
            double ms = s_Timer.Elapsed.TotalMilliseconds;
            for (int k = 0; k < s_Due.Count && k < s_Steps.Count; k++)
            {
                if (s_Steps[k].Substeps == 0) continue; // its frame was cancelled
                try { s_Due[k].EndStep(s_Steps[k], ms); }
                catch (System.Exception e) { Debug.LogException(e, s_Due[k]); } // an event handler's failure, that body's only
            }
            s_Due.Clear();
            s_Members.Clear();
            if (failed is System.AggregateException several) foreach (var e in several.InnerExceptions) Debug.LogException(e);
            else if (failed != null) Debug.LogException(failed);
        }
    }
}
