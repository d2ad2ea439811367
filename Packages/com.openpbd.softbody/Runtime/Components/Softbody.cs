using System;
using System.Collections.Generic;
using OpenPbd.Collision;
using OpenPbd.Constraints;
using OpenPbd.Dynamics;
using OpenPbd.IO;
using OpenPbd.Solver;
using OpenPbd.UnityScene;
using Unity.Collections;
using Unity.Mathematics;
using UnityEngine;

namespace OpenPbd.Components
{
    /// <summary>
    /// The thesis' Softbody: owns a <see cref="VerletParticleSystem"/> of particles and sticks built from its
    /// <see cref="source"/> and placed by the GameObject's transform, and steps it (substeps of Verlet integration with
    /// Gauss-Seidel projection of sticks, pins and the scene's colliders, <see cref="SoftbodySimulation"/>) in FixedUpdate,
    /// or in Update with the frame's dt. A thin layer: the graph comes from <see cref="SoftbodySource"/> and
    /// <see cref="BodyPlacement"/>, the colliders from <see cref="SceneColliders"/>, the physics from the core.
    /// OnEnable allocates the native state (or Start, when the source is set only after AddComponent) and OnDisable frees
    /// it, so disabling, domain reloads and scene unloads leave no native memory behind. A <see cref="Skin"/> draws it.
    /// </summary>
    [DisallowMultipleComponent]
    [AddComponentMenu("OpenPBD/Softbody")]
    [HelpURL(SoftbodyDocs.SoftbodyComponent)]
    public sealed class Softbody : MonoBehaviour
    {
        [Tooltip("Where the particle graph comes from; it is placed by this GameObject's transform.")]
        public SoftbodySource source = SoftbodySource.Default;

        [Tooltip("Solver, collision and update settings.")]
        public SoftbodySettings settings = SoftbodySettings.Default;

        [Tooltip("Pins moved in the editor (Move Softbody Pins): each holds its particle at a new anchor, in local space.")]
        public List<PinAnchorOverride> pinAnchors = new List<PinAnchorOverride>();

        SoftbodySimulation m_Simulation;
        SceneColliders m_Scene;
        AnchorSpringSolver m_Springs;
        ParticleCollisionSolver m_SelfCollision;
        ParticleConfig m_Config; // the graph as read, for applying changed settings to the live body
        SoftbodySource m_BuiltSource, m_AttemptedSource;
        SoftbodySettings m_BuiltSettings;
        bool m_Attempted, m_WarnedSettings;
        SoftbodySettings? m_SpeedWarning; // the settings the speed-limit warning was given under, null until given
        readonly List<string> m_Messages = new List<string>();
        readonly List<bool> m_MessageIsError = new List<bool>();
        readonly System.Diagnostics.Stopwatch m_StepTimer = new System.Diagnostics.Stopwatch();
        int m_JBeamTriangles = -1;

        // Sleeping: the policy's state (SleepPolicy), the body's world bounds after its last step, and what the scene looked
        // like when it fell asleep (a difference wakes it). Every enabled body is in SoftbodyWorld.Bodies, for the triggers between bodies.
        SleepState m_Sleep;

        /// <summary>Whether the body is in <see cref="SoftbodyWorld.Bodies"/>, and its index in <see cref="SoftbodyWorld.AwakeBodies"/> (-1: not there).</summary>
        internal bool Registered;
        internal int AwakeSlot = -1;
        WorldBounds m_Bounds = WorldBounds.Empty;
        float m_MaxSpeed; // the fastest particle after the last step (m/s): how far the body can reach a sleeping one in a step
        SoftbodySettings m_SleepSettings;
        Vector3 m_SleepGravity, m_SleepPosition, m_SleepScale;
        Quaternion m_SleepRotation;

        /// <summary>Raised after the graph was (re)built: a Skin rebinds.</summary>
        public event Action<Softbody> Rebuilt;

        /// <summary>Raised when the native state is freed (disabled, destroyed, or before a rebuild): a Skin lets go of it.</summary>
        public event Action<Softbody> Released;

        /// <summary>Raised once for each stick that breaks, with the stick's id (its index in the graph).</summary>
        public event Action<Softbody, int> StickBroken;

        /// <summary>Whether the body is built and simulating.</summary>
        public bool IsBuilt => m_Simulation != null;

        /// <summary>The core simulation (null until built): settings, solvers, the particle system.</summary>
        public SoftbodySimulation Simulation => m_Simulation;

        /// <summary>The particles (null until built). Their positions are relative to <see cref="Origin"/>.</summary>
        public VerletParticleSystem Particles => m_Simulation?.System;

        /// <summary>The scene link: the Unity colliders the body currently collides with.</summary>
        public SceneColliders SceneColliders => m_Scene;

        /// <summary>The loader's and the builder's warnings and errors of the last build, with file, line and column where known.</summary>
        public IReadOnlyList<string> Messages => m_Messages;

        /// <summary>Whether <see cref="Messages"/>[<paramref name="index"/>] is an error (else a warning).</summary>
        public bool IsErrorMessage(int index) => m_MessageIsError[index];

        /// <summary>The triangles of the JBeam model the graph was read from (collision surfaces, not simulated), or -1 when it was not read from JBeam.</summary>
        public int JBeamTriangleCount => IsBuilt ? m_JBeamTriangles : -1;

        /// <summary>
        /// Wall-clock time (ms) of the last step's simulation: the solver's substeps (0 before the first step). For a body
        /// stepped by <see cref="SoftbodyWorld"/>, the step of every body stepped with it, which share the worker threads.
        /// </summary>
        public double LastStepMilliseconds { get; private set; }

        /// <summary>World position of the body's frame: world = Origin + local position.</summary>
        public double3 Origin => m_Simulation != null ? m_Simulation.System.Origin : double3.zero;

        public int ParticleCount => m_Simulation?.System.ParticleCount ?? 0;
        public int StickCount => m_Simulation?.System.StickCount ?? 0;

        /// <summary>Read-only view of the particles' positions in the body's frame (add <see cref="Origin"/> for world).</summary>
        public NativeArray<float3>.ReadOnly LocalPositions => RequireBuilt().System.Positions.AsReadOnly();

        /// <summary>Read-only view of the particles' mean velocities over the last substep (m/s).</summary>
        public NativeArray<float3>.ReadOnly Velocities => RequireBuilt().System.Velocities.AsReadOnly();

        void OnEnable()
        {
            SoftbodyWorld.Register(this);
            // A body added by AddComponent at runtime gets its source right after: it is built at Start then.
            if (source.IsSet(gameObject)) Build();
        }

        void Start()
        {
            if (!IsBuilt && !m_Attempted) Build();
        }

        void OnDisable()
        {
            SoftbodyWorld.Unregister(this);
            Release();
            m_Attempted = false;
        }

        void OnValidate()
        {
            var changes = new List<string>();
            if (settings.Sanitize(changes)) Debug.LogWarning($"Softbody '{name}': out-of-range settings changed: {string.Join(", ", changes)}", this);
        }

        void FixedUpdate()
        {
            if (settings.updateMode == SoftbodyUpdateMode.FixedUpdate) SoftbodyWorld.StepDue(this, Time.deltaTime);
        }

        void Update()
        {
            if (settings.updateMode == SoftbodyUpdateMode.Update) SoftbodyWorld.StepDue(this, Time.deltaTime);
        }

        /// <summary>
        /// Steps the body by <paramref name="dt"/> seconds alone, waiting for its own jobs (the component is stepped with
        /// every other body by <see cref="SoftbodyWorld"/>; call this yourself only with the update mode's method not
        /// running). A changed source or graph setting rebuilds first; gravity is read from Physics.gravity every step.
        /// Does nothing for dt &lt;= 0 (a paused game).
        /// </summary>
        public void Step(float dt)
        {
            if (!BeginStep(dt)) return;
            m_StepTimer.Restart();
            FrameStep step = m_Simulation.Step(dt);
            EndStep(step, m_StepTimer.Elapsed.TotalMilliseconds);
        }

        /// <summary>
        /// The main-thread work before a step's jobs: rebuilds for a changed source, applies changed settings, checks the
        /// wake triggers of a sleeping body and the level of detail, and gives the simulation this step's settings.
        /// Returns whether the body steps now (built, awake, not frozen).
        /// </summary>
        internal bool BeginStep(float dt)
        {
            if (!(dt > 0f)) return false;
            if (float.IsPositiveInfinity(dt)) throw new ArgumentException($"Softbody '{name}': dt must be finite, got {dt}", nameof(dt));
            if (m_Simulation != null && m_Simulation.IsStepping) m_Simulation.CancelStep(); // left mid-frame by an exception: step again
            if (settings.Sanitize() && !m_WarnedSettings)
            {
                m_WarnedSettings = true; // set from code out of range: clamped every step, said once
                Debug.LogWarning($"Softbody '{name}': settings out of range were clamped (see SoftbodySettings.Sanitize)", this);
            }
            if (IsBuilt && !m_BuiltSource.Equals(source)) Rebuild(); // a new graph: rebuilt at the transform's pose
            else if (IsBuilt && GraphSettingsChanged()) ApplyGraphSettings(); // same graph: changed in place, no jump
            else if (!IsBuilt && !m_AttemptedSource.Equals(source)) Build(); // a failed source was changed: try again
            if (!IsBuilt) return false;
            if (m_Sleep.Asleep)
            {
                WakeReason reason = WakeTrigger(dt);
                if (reason == WakeReason.None) { SleptSteps++; return false; } // asleep: no job, the state untouched
                Wake(reason);
            }
            int substeps = DetailPolicy.Substeps(settings.substeps, settings.ToDetailSettings(), settings.levelOfDetail ? NearestCameraDistance() : 0f,
                !settings.levelOfDetail || IsSeen());
            DetailSubsteps = substeps;
            if (substeps == 0) { FrozenSteps++; return false; } // unseen and frozen: no job, the skin keeps its pose
            Vector3 g = Physics.gravity;
            SolverSettings solverSettings = settings.ToSolverSettings(new float3(g.x, g.y, g.z));
            solverSettings.Substeps = substeps;
            m_Simulation.Settings = solverSettings;
            m_Simulation.BoundsRadius = settings.ToCollisionSettings().DefaultRadius;
            m_Scene.LayerMask = settings.collisionLayers;
            return true;
        }

        /// <summary>How <see cref="SoftbodyWorld"/> steps this body with the others (valid after <see cref="BeginStep"/> returned true).</summary>
        internal WorldMember WorldMember
        {
            get
            {
                CollisionSettings collision = settings.ToCollisionSettings();
                return new WorldMember
                {
                    Simulation = m_Simulation,
                    DefaultRadius = collision.DefaultRadius,
                    Layer = gameObject.layer,
                    CollisionMask = settings.collisionLayers,
                    MaxDepenetrationSpeed = collision.MaxDepenetrationSpeed,
                };
            }
        }

        /// <summary>The main-thread work after a step's jobs completed: impulses on rigidbodies, bounds, the sleep timer.</summary>
        internal void EndStep(FrameStep step, double milliseconds)
        {
            m_Scene.ApplyImpulses();
            LastStepMilliseconds = milliseconds;
            m_Bounds = m_Simulation.StepBounds; // computed by the step's last job, as UpdateBounds would here
            m_MaxSpeed = m_Simulation.StepMaxSpeed;
            if (VerletIntegration.AtSpeedLimit(m_MaxSpeed, settings.maxSpeed) && !(m_SpeedWarning is SoftbodySettings warned && SoftbodySettings.Same(settings, warned))) WarnAtSpeedLimit();
            SetSleep(SleepPolicy.AfterStep(m_Sleep, settings.ToSleepSettings(), m_MaxSpeed, step.SimulatedDt));
            if (m_Sleep.Asleep) FallAsleep();
        }

        /// <summary>
        /// A particle reached the speed clamp at the end of a step, where a diverging body ends up (one iteration cannot
        /// hold a large stiff graph: see the manual's performance page) and a legitimately fast one is slowed. Said once per
        /// body and settings: again after a rebuild or once any setting changed (the advice followed, say).
        /// </summary>
        void WarnAtSpeedLimit()
        {
            m_SpeedWarning = settings;
            string substeps = DetailSubsteps < settings.substeps ? $" (level of detail: {DetailSubsteps} substeps)" : "";
            Debug.LogWarning(FormattableString.Invariant(
                $"Softbody '{name}': particles reached maxSpeed ({settings.maxSpeed:G4} m/s), where every substep clamps them{substeps}. If the body is not meant to move that fast, it is diverging: raise iterations or substeps, or use the Colored solver mode; otherwise raise maxSpeed."), this);
        }

        #region Sleeping

        /// <summary>Raised when the body falls asleep (<see cref="Sleep"/>, or still for <see cref="SoftbodySettings.sleepTime"/>).</summary>
        public event Action<Softbody> FellAsleep;

        /// <summary>Raised when a sleeping body wakes, with what woke it.</summary>
        public event Action<Softbody, WakeReason> WokeUp;

        /// <summary>
        /// Whether the body sleeps: it is not stepped (no job is scheduled for it, <see cref="SoftbodySimulation.Frame"/> does
        /// not advance) and its state stays as it was, bit for bit, until a change wakes it (<see cref="WakeReason"/>).
        /// </summary>
        public bool IsSleeping => m_Sleep.Asleep;

        /// <summary>What woke the body last (None if it never slept).</summary>
        public WakeReason LastWakeReason => m_Sleep.LastWake;

        /// <summary>Steps skipped because the body slept (work not done).</summary>
        public int SleptSteps { get; private set; }

        /// <summary>The particles' world bounds, grown by their radii, after the last step (empty until built).</summary>
        public WorldBounds WorldBounds => m_Bounds;

        /// <summary>Puts the body to sleep now (a body placed at rest); it wakes on the next change. Ignored when sleeping is off or the body is not built.</summary>
        public void Sleep()
        {
            if (!IsBuilt || !settings.sleeping || m_Sleep.Asleep) return;
            SleepState asleep = m_Sleep;
            asleep.Asleep = true;
            SetSleep(asleep);
            FallAsleep();
        }

        /// <summary>Wakes the body (<see cref="WakeReason.Requested"/>); an awake body restarts its still timer.</summary>
        public void WakeUp() => Wake(WakeReason.Requested);

        void Wake(WakeReason reason)
        {
            bool was = m_Sleep.Asleep;
            SetSleep(SleepPolicy.Wake(m_Sleep, reason));
            if (was) WokeUp?.Invoke(this, reason);
        }

        void SetSleep(SleepState state)
        {
            m_Sleep = state;
            SoftbodyWorld.SleepChanged(this);
        }

        void FallAsleep()
        {
            m_Scene.ForgetSleepBox();
            SoftbodyWorld.ForgetSleeper(m_Scene); // its frames since its group's last check are new to the group: it joins again
            m_SleepSettings = settings;
            m_SleepGravity = Physics.gravity;
            m_SleepPosition = transform.position;
            m_SleepRotation = transform.rotation;
            m_SleepScale = transform.lossyScale;
            FellAsleep?.Invoke(this);
        }

        void UpdateBounds()
        {
            var system = m_Simulation.System;
            m_Bounds = SleepPolicy.Bounds(system.Positions.AsReadOnly(), system.Radii.AsReadOnly(), settings.ToCollisionSettings().DefaultRadius, system.Origin);
        }

        /// <summary>What, if anything, changed since the body fell asleep (main-thread checks; no job).</summary>
        WakeReason WakeTrigger(float dt)
        {
            if (!SoftbodySettings.Same(settings, m_SleepSettings)) return WakeReason.Settings;
            if (!Physics.gravity.Equals(m_SleepGravity)) return WakeReason.Gravity;
            var t = transform;
            if (!t.position.Equals(m_SleepPosition) || !t.rotation.Equals(m_SleepRotation) || !t.lossyScale.Equals(m_SleepScale)) return WakeReason.Transform;
            if (SoftbodyWorld.SleeperSceneChanged(this, dt)) return WakeReason.Contact; // no query of its own while its group saw no change near it
            float margin = SleepSettings.Default.ContactMargin;
            var awake = SoftbodyWorld.AwakeBodies; // the awake ones only: a sleeper costs nothing per other sleeper
            for (int i = 0; i < awake.Count; i++) // not foreach: a sleeping body allocates nothing
            {
                var other = awake[i];
                if (!ReferenceEquals(other, this) && other.IsBuilt && SleepPolicy.Near(m_Bounds, other.m_Bounds, margin + other.m_MaxSpeed * dt))
                    return WakeReason.Contact; // within reach this step: woken before the other body gets there
            }
            return WakeReason.None;
        }

        /// <summary>A stick of this body broke at <paramref name="worldPoint"/>: sleeping bodies near it wake.</summary>
        void WakeNear(double3 worldPoint)
        {
            float distance = SleepSettings.Default.BreakDistance;
            var bodies = SoftbodyWorld.Bodies;
            for (int i = 0; i < bodies.Count; i++)
            {
                var other = bodies[i];
                if (other != this && other.m_Sleep.Asleep && SleepPolicy.Near(other.m_Bounds, worldPoint, distance)) other.Wake(WakeReason.StickBroken);
            }
        }

        #endregion

        #region Level of detail

        static Camera[] s_Cameras = new Camera[4];
        Renderer[] m_Renderers;
        bool m_RenderersFound;

        /// <summary>The substeps the last step ran, or would have run (0: frozen), after the level of detail (<see cref="DetailPolicy"/>).</summary>
        public int DetailSubsteps { get; private set; }

        /// <summary>Steps skipped because the body was unseen with <see cref="SoftbodySettings.freezeWhenInvisible"/> (work not done).</summary>
        public int FrozenSteps { get; private set; }

        /// <summary>The distance (m) from the nearest enabled camera to the body's bounds (0 inside them), +infinity with no camera. Allocates nothing once the buffer has grown.</summary>
        public float NearestCameraDistance()
        {
            int count = Camera.allCamerasCount;
            if (count > s_Cameras.Length) s_Cameras = new Camera[math.max(count, 2 * s_Cameras.Length)];
            count = Camera.GetAllCameras(s_Cameras);
            double best = double.PositiveInfinity;
            for (int i = 0; i < count; i++)
            {
                Vector3 p = s_Cameras[i].transform.position;
                double dx = Math.Max(Math.Max(m_Bounds.Min.x - p.x, p.x - m_Bounds.Max.x), 0.0);
                double dy = Math.Max(Math.Max(m_Bounds.Min.y - p.y, p.y - m_Bounds.Max.y), 0.0);
                double dz = Math.Max(Math.Max(m_Bounds.Min.z - p.z, p.z - m_Bounds.Max.z), 0.0);
                best = Math.Min(best, Math.Sqrt(dx * dx + dy * dy + dz * dz));
                s_Cameras[i] = null;
            }
            return (float)best;
        }

        /// <summary>Whether a camera sees one of the body's renderers (this GameObject's and its children's, Renderer.isVisible); true when it has none.</summary>
        public bool IsSeen()
        {
            if (!m_RenderersFound)
            {
                m_Renderers = GetComponentsInChildren<Renderer>(true); // once per build: the renderers a Skin adds are there by the first step
                m_RenderersFound = true;
            }
            if (m_Renderers.Length == 0) return true;
            foreach (var r in m_Renderers) if (r != null && r.isVisible) return true;
            return false;
        }

        #endregion

        /// <summary>Frees the native state and builds the graph again from the source, at the transform's current pose.</summary>
        public void Rebuild()
        {
            Release();
            Build();
        }

        bool GraphSettingsChanged()
        {
            var a = m_BuiltSettings;
            var b = settings;
            return a.model != b.model || !a.complianceScale.Equals(b.complianceScale) || !a.stiffness.Equals(b.stiffness) ||
                   !a.massScale.Equals(b.massScale) || !a.particleRadius.Equals(b.particleRadius) ||
                   a.selfCollision != b.selfCollision || a.twoWayCoupling != b.twoWayCoupling;
        }

        /// <summary>
        /// Applies changed graph settings to the running body, keeping its state: every stick's model, compliance and
        /// stiffness from the graph as read (its rest length and broken state stay), every particle's mass (pinned ones stay
        /// pinned) and radius, the collision settings, and the self-collision solver.
        /// </summary>
        void ApplyGraphSettings()
        {
            var system = m_Simulation.System;
            for (int slot = 0; slot < system.StickCount; slot++)
            {
                Stick live = system.Sticks[slot];
                Stick wanted = settings.Apply(m_Config.Sticks[live.Id]);
                live.Model = wanted.Model;
                live.Compliance = wanted.Compliance;
                live.Stiffness = wanted.Stiffness;
                system.Sticks[slot] = live;
            }
            for (int i = 0; i < system.ParticleCount; i++)
            {
                Particle p = settings.Apply(m_Config.Particles[i]);
                system.Masses[i] = p.Mass;
                if (system.InverseMasses[i] != 0f) system.InverseMasses[i] = 1f / p.Mass;
                system.Radii[i] = p.Radius;
            }
            m_Scene.Settings = settings.ToCollisionSettings();
            if (settings.selfCollision != (m_SelfCollision != null))
            {
                if (m_SelfCollision != null) m_Simulation.RemoveConstraintSolver(m_SelfCollision);
                m_SelfCollision = settings.selfCollision ? new ParticleCollisionSolver(system, settings.ToCollisionSettings().DefaultRadius) : null;
                if (m_SelfCollision != null) m_Simulation.AddConstraintSolver(m_SelfCollision, true);
            }
            m_BuiltSettings = settings;
        }

        void Build()
        {
            if (IsBuilt) return;
            m_Attempted = true;
            m_SpeedWarning = null; // a new body: its speed limit is said again
            m_AttemptedSource = source;
            m_Messages.Clear();
            m_MessageIsError.Clear();
            settings.Sanitize();
            BodyReadResult read = source.Read(gameObject, out string error);
            if (read != null)
            {
                foreach (var w in read.Warnings) Report(w.ToString(), false);
                foreach (var e in read.Errors) Report(e.ToString(), true);
            }
            if (error != null) { Report(error, true); return; }
            if (read == null || !read.Succeeded) { Report("the graph has errors or no particles: nothing to simulate", true); return; }
            try
            {
                var placed = BodyPlacement.Place(read.Config, transform, settings, source.BuildsAtScale, pinAnchors);
                Vector3 g = Physics.gravity;
                var simulation = new SoftbodySimulation(placed.CreateSystem(), settings.ToSolverSettings(new float3(g.x, g.y, g.z)));
                for (int i = 0; i < placed.Particles.Count; i++) simulation.SetVelocity(i, placed.Particles[i].Velocity);
                m_Scene = new SceneColliders(settings.ToCollisionSettings(), placed.Colliders) { LayerMask = settings.collisionLayers, IgnoredRoot = transform };
                simulation.AddConstraintSolver(m_Scene, true);
                if (settings.selfCollision)
                {
                    m_SelfCollision = new ParticleCollisionSolver(simulation.System, settings.ToCollisionSettings().DefaultRadius);
                    simulation.AddConstraintSolver(m_SelfCollision, true);
                }
                m_Config = read.Config;
                m_JBeamTriangles = read.JBeamModel?.Triangles.Count ?? -1;
                simulation.StickBroken += OnStickBroken;
                m_Simulation = simulation;
            }
            catch (ArgumentException e)
            {
                Report($"the graph cannot be simulated: {e.Message}", true);
                Release();
                return;
            }
            m_BuiltSource = source;
            m_BuiltSettings = settings;
            UpdateBounds();
            Rebuilt?.Invoke(this);
        }

        void Report(string message, bool error)
        {
            string text = $"Softbody '{name}': {message}";
            m_Messages.Add(text);
            m_MessageIsError.Add(error);
            if (error) Debug.LogError(text, this);
            else Debug.LogWarning(text, this);
        }

        void OnStickBroken(int stick)
        {
            var system = m_Simulation.System;
            Stick s = system.Sticks[system.StickSlot(stick)];
            WakeNear(system.Origin + (double3)((system.Positions[s.A] + system.Positions[s.B]) * 0.5f));
            StickBroken?.Invoke(this, stick);
        }

        /// <summary>
        /// Frees the native state (the body is unbuilt until <see cref="Rebuild"/>, or OnEnable). OnDisable calls it; call
        /// it yourself for a body built by <see cref="Rebuild"/> in edit mode (an editor tool's preview), where Unity sends
        /// this script no OnDisable. Raises <see cref="Released"/> first. Does nothing when the body is not built.
        /// </summary>
        public void Release()
        {
            if (m_Simulation == null) return;
            Released?.Invoke(this);
            m_Simulation.StickBroken -= OnStickBroken;
            m_Simulation.Dispose();
            m_Simulation = null;
            SoftbodyWorld.ForgetSleeper(m_Scene);
            m_Scene = null;
            m_Springs = null;
            m_SelfCollision = null;
            m_Config = null;
            m_JBeamTriangles = -1;
            LastStepMilliseconds = 0;
            SetSleep(default);
            m_Bounds = WorldBounds.Empty;
            m_RenderersFound = false; // found again at the next step: a Skin added since counts
        }

        SoftbodySimulation RequireBuilt() =>
            m_Simulation ?? throw new InvalidOperationException($"Softbody '{name}' is not built (disabled, or its source failed: see Messages)");

        // ---- Gameplay API (world space) ----

        /// <summary>World position of particle <paramref name="index"/>.</summary>
        public Vector3 GetPosition(int index) => ToVector3(RequireBuilt().System.WorldPosition(index));

        /// <summary>Velocity of particle <paramref name="index"/> (m/s).</summary>
        public Vector3 GetVelocity(int index) => ToVector3(RequireBuilt().Velocity(index));

        /// <summary>Adds a force (N) to particle <paramref name="index"/> for the next step.</summary>
        public void AddForce(int index, Vector3 force)
        {
            RequireBuilt().System.AddForce(index, ToFloat3(force));
            Wake(WakeReason.Force);
        }

        /// <summary>Adds an impulse (N s) to particle <paramref name="index"/> now: its velocity changes by J / m.</summary>
        public void AddImpulse(int index, Vector3 impulse)
        {
            RequireBuilt().AddImpulse(index, ToFloat3(impulse));
            Wake(WakeReason.Force);
        }

        /// <summary>Adds a force (N) for the next step at the particle closest to <paramref name="worldPoint"/>; returns it.</summary>
        public int AddForceAtPosition(Vector3 force, Vector3 worldPoint)
        {
            int i = GetClosestParticleTo(worldPoint);
            AddForce(i, force);
            return i;
        }

        /// <summary>Adds an impulse (N s) now at the particle closest to <paramref name="worldPoint"/>; returns it.</summary>
        public int AddImpulseAtPosition(Vector3 impulse, Vector3 worldPoint)
        {
            int i = GetClosestParticleTo(worldPoint);
            AddImpulse(i, impulse);
            return i;
        }

        /// <summary>Pins particle <paramref name="index"/> where it is now. Returns the pin's index.</summary>
        public int Pin(int index)
        {
            int pin = RequireBuilt().System.AddPin(index, RequireBuilt().System.Positions[index]);
            Wake(WakeReason.Pin);
            return pin;
        }

        /// <summary>Pins particle <paramref name="index"/> at world point <paramref name="worldAnchor"/>. Returns the pin's index.</summary>
        public int Pin(int index, Vector3 worldAnchor)
        {
            int pin = RequireBuilt().System.AddPin(index, ToLocal(worldAnchor));
            Wake(WakeReason.Pin);
            return pin;
        }

        /// <summary>Releases particle <paramref name="index"/>'s pin, keeping the pin's velocity. Returns whether it was pinned.</summary>
        public bool Unpin(int index)
        {
            bool was = RequireBuilt().RemovePin(index);
            if (was) Wake(WakeReason.Pin);
            return was;
        }

        /// <summary>Moves the anchor of particle <paramref name="index"/>'s pin to <paramref name="worldAnchor"/> (ArgumentException if it is not pinned).</summary>
        public void MoveAnchor(int index, Vector3 worldAnchor)
        {
            var system = RequireBuilt().System;
            int pin = system.PinOf(index);
            if (pin < 0) throw new ArgumentException($"particle {index} of Softbody '{name}' is not pinned", nameof(index));
            system.SetAnchor(pin, ToLocal(worldAnchor));
            Wake(WakeReason.Pin);
        }

        /// <summary>
        /// Attaches a soft pin: a spring of <paramref name="compliance"/> (m/N; stiffness 1 / compliance) and
        /// <paramref name="damping"/> (N s/m) pulling particle <paramref name="index"/> toward <paramref name="worldAnchor"/>
        /// (<see cref="AnchorSpringConstraint"/>). The particle keeps its mass. Returns the spring's id, valid until that
        /// spring is removed or the body is rebuilt (removing other springs does not change it).
        /// </summary>
        public int AddSpring(int index, Vector3 worldAnchor, float compliance, float damping)
        {
            var simulation = RequireBuilt();
            Check.Index(index, simulation.System.ParticleCount, nameof(index));
            if (m_Springs == null)
            {
                m_Springs = new AnchorSpringSolver(simulation.System);
                simulation.AddConstraintSolver(m_Springs, true);
            }
            int id = m_Springs.Add(index, ToLocal(worldAnchor), compliance, damping);
            Wake(WakeReason.Pin);
            return id;
        }

        /// <summary>Moves the anchor of spring id <paramref name="spring"/> to <paramref name="worldAnchor"/>.</summary>
        public void MoveSpring(int spring, Vector3 worldAnchor)
        {
            RequireSprings().SetAnchor(spring, ToLocal(worldAnchor));
            Wake(WakeReason.Pin);
        }

        /// <summary>Removes spring id <paramref name="spring"/>.</summary>
        public void RemoveSpring(int spring)
        {
            RequireSprings().Remove(spring);
            Wake(WakeReason.Pin);
        }

        /// <summary>Whether spring id <paramref name="spring"/> is attached.</summary>
        public bool HasSpring(int spring) => m_Springs != null && m_Springs.Contains(spring);

        /// <summary>The soft pins attached now.</summary>
        public int SpringCount => m_Springs?.Count ?? 0;

        AnchorSpringSolver RequireSprings()
        {
            RequireBuilt();
            return m_Springs ?? throw new ArgumentException($"Softbody '{name}' has no springs");
        }

        /// <summary>The thesis' GetClosestParticleTo: the index of the particle nearest <paramref name="worldPoint"/>, or -1 when there is none.</summary>
        public int GetClosestParticleTo(Vector3 worldPoint)
        {
            var system = RequireBuilt().System;
            float3 p = ToLocal(worldPoint);
            int best = -1;
            float bestDistance = float.PositiveInfinity;
            for (int i = 0; i < system.ParticleCount; i++)
            {
                float d = math.distancesq(system.Positions[i], p);
                if (d < bestDistance) { bestDistance = d; best = i; }
            }
            return best;
        }

        /// <summary>Floating origin: the world moved by <paramref name="worldShift"/>; the body and its colliders move with it.</summary>
        public void ShiftOrigin(Vector3 worldShift)
        {
            var shift = new double3(worldShift.x, worldShift.y, worldShift.z);
            RequireBuilt().ShiftOrigin(shift);
            m_SleepPosition += worldShift; // the world moved, this transform with it: not a user's move
            m_Bounds = m_Bounds.Moved(shift);
        }

        #region Preview (the editor's gizmos)

        [NonSerialized] SoftbodyPreview m_Preview;

        /// <summary>
        /// The graph the source would build, placed by the transform (positions relative to its Origin, the transform's
        /// position), without simulating: the editor draws it in edit mode. Read once and cached until the source, the
        /// placement's settings, the transform or a mesh source's mesh changes (a cached call allocates nothing); null
        /// when the source has nothing to read or fails. Do not modify the returned lists.
        /// </summary>
        public BodyPlacement PreviewGraph() => (m_Preview ??= new SoftbodyPreview()).Graph(this);

        #endregion

        float3 ToLocal(Vector3 world) => RequireBuilt().System.ToLocal(new double3(world.x, world.y, world.z));
        static float3 ToFloat3(Vector3 v) => new float3(v.x, v.y, v.z);
        static Vector3 ToVector3(float3 v) => new Vector3(v.x, v.y, v.z);
        static Vector3 ToVector3(double3 v) => new Vector3((float)v.x, (float)v.y, (float)v.z);
    }
}
