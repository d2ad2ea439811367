using System;
using System.Collections.Generic;
using OpenPbd.Collision;
using OpenPbd.Dynamics;
using OpenPbd.Solver;
using Unity.Mathematics;
using UnityEngine;

namespace OpenPbd.Components
{
    /// <summary>When a <see cref="Softbody"/> steps.</summary>
    public enum SoftbodyUpdateMode
    {
        /// <summary>In FixedUpdate with Time.fixedDeltaTime, before each physics step: fixed frames, in step with the colliders' Rigidbodies (the default).</summary>
        FixedUpdate = 0,
        /// <summary>In Update with the frame's Time.deltaTime, as in the thesis: one step per rendered frame.</summary>
        Update = 1,
    }

    /// <summary>Which stick model a <see cref="Softbody"/> uses.</summary>
    public enum SoftbodyStickModel
    {
        /// <summary>As the graph's source gives it (XPBD for JBeam beams and lattices, as written in a JSON file).</summary>
        AsAuthored = 0,
        /// <summary>Every elastic stick is XPBD, compliance times <see cref="SoftbodySettings.complianceScale"/> (iteration-independent stiffness).</summary>
        Xpbd = 1,
        /// <summary>Every elastic stick is PBD with <see cref="SoftbodySettings.stiffness"/> (the thesis' model; stiffness depends on substeps and iterations).</summary>
        Pbd = 2,
    }

    /// <summary>
    /// The serialized settings of a <see cref="Softbody"/>, in SI units, and how they map onto the core's
    /// <see cref="SolverSettings"/>, <see cref="CollisionSettings"/> and particle graph. <see cref="Sanitize"/> brings any
    /// value into its range and says what it changed (OnValidate logs it).
    /// </summary>
    [Serializable]
    public struct SoftbodySettings
    {
        public const int MaxSubsteps = 200, MaxIterations = 50;

        [Tooltip("Substeps per step: more substeps make stiff bodies stiffer and stable (Macklin et al. 2019). 1 to 200.")]
        [Range(1, MaxSubsteps)] public int substeps;
        [Tooltip("Gauss-Seidel iterations per substep. 1 is best for a given cost (Small Steps); more only for PBD. 1 to 50.")]
        [Range(1, MaxIterations)] public int iterations;
        [Tooltip("The stick model: as authored, XPBD with compliance times the scale, or PBD with one stiffness.")]
        public SoftbodyStickModel model;
        [Tooltip("XPBD: multiplies every stick's compliance (m/N). 0 is rigid, 2 is twice as soft.")]
        [Min(0f)] public float complianceScale;
        [Tooltip("PBD: the stiffness of every stick, 0 to 1.")]
        [Range(0f, 1f)] public float stiffness;
        [Tooltip("Fraction of the velocity removed per substep, 0 to 0.99.")]
        [Range(0f, 0.99f)] public float drag;
        [Tooltip("Gravity is Physics.gravity times this.")]
        public float gravityScale;
        [Tooltip("Particle speeds are clamped to this (m/s).")]
        [Min(0.001f)] public float maxSpeed;
        [Tooltip("Collision radius of every particle (m); 0 keeps the graph's radii.")]
        [Min(0f)] public float particleRadius;
        [Tooltip("Multiplies every particle's mass.")]
        [Min(0.0001f)] public float massScale;
        [Tooltip("The layers whose colliders the body collides with.")]
        public LayerMask collisionLayers;
        [Tooltip("Particles of this body collide with each other (a spatial hash; costs per particle).")]
        public bool selfCollision;
        [Tooltip("The body pushes dynamic Rigidbodies back (AddForceAtPosition with the contact impulses).")]
        public bool twoWayCoupling;
        [Tooltip("FixedUpdate (in step with the physics, the default) or Update with the frame's dt (the thesis).")]
        public SoftbodyUpdateMode updateMode;
        [Tooltip("Sequential Gauss-Seidel, or colour batches projected by parallel jobs (large bodies).")]
        public SolverMode solverMode;
        [Tooltip("The body sleeps (is not stepped, its state kept) once every particle stayed slower than Sleep Speed for Sleep Time, and wakes on any change near it.")]
        public bool sleeping;
        [Tooltip("The body may sleep while every particle is slower than this (m/s).")]
        [Min(0f)] public float sleepSpeed;
        [Tooltip("How long every particle must stay slower than Sleep Speed before the body sleeps (s).")]
        [Min(0f)] public float sleepTime;
        [Tooltip("Level of detail: far from every camera, or unseen, the body runs fewer substeps (XPBD: the same stiffness, less accuracy).")]
        public bool levelOfDetail;
        [Tooltip("Level of detail: full substeps up to this distance from the nearest camera (m).")]
        [Min(0f)] public float lodNearDistance;
        [Tooltip("Level of detail: Far Substeps from this distance on (m); a linear blend between.")]
        [Min(0f)] public float lodFarDistance;
        [Tooltip("Level of detail: substeps far from every camera.")]
        [Range(1, MaxSubsteps)] public int lodFarSubsteps;
        [Tooltip("Level of detail: substeps while no camera sees the body's renderers.")]
        [Range(1, MaxSubsteps)] public int lodInvisibleSubsteps;
        [Tooltip("Level of detail: an unseen body is not stepped at all and keeps its skin's last pose.")]
        public bool freezeWhenInvisible;

        static readonly SoftbodySettings s_Default = Default;

        public static SoftbodySettings Default => new SoftbodySettings
        {
            substeps = 10,
            iterations = 1,
            model = SoftbodyStickModel.AsAuthored,
            complianceScale = 1f,
            stiffness = 1f,
            drag = 0f,
            gravityScale = 1f,
            maxSpeed = 500f,
            particleRadius = 0f,
            massScale = 1f,
            collisionLayers = Physics.DefaultRaycastLayers,
            selfCollision = false,
            twoWayCoupling = false,
            updateMode = SoftbodyUpdateMode.FixedUpdate,
            solverMode = SolverMode.Sequential,
            sleeping = true,
            sleepSpeed = SleepSettings.Default.SpeedThreshold,
            sleepTime = SleepSettings.Default.TimeToSleep,
            levelOfDetail = DetailSettings.Default.Enabled,
            lodNearDistance = DetailSettings.Default.NearDistance,
            lodFarDistance = DetailSettings.Default.FarDistance,
            lodFarSubsteps = DetailSettings.Default.FarSubsteps,
            lodInvisibleSubsteps = DetailSettings.Default.InvisibleSubsteps,
            freezeWhenInvisible = DetailSettings.Default.FreezeWhenInvisible,
        };

        /// <summary>
        /// Brings every value into its range (NaN and infinities to the default). Returns whether anything changed, and adds
        /// to <paramref name="changes"/> (when given) what, as "field: old -> new". Allocates nothing when all is in range.
        /// </summary>
        public bool Sanitize(List<string> changes = null)
        {
            SoftbodySettings d = s_Default; // every body calls this every step: not a new Default each time
            bool changed = false;
            substeps = Clamp(nameof(substeps), substeps, 1, MaxSubsteps, changes, ref changed);
            iterations = Clamp(nameof(iterations), iterations, 1, MaxIterations, changes, ref changed);
            if (model < SoftbodyStickModel.AsAuthored || model > SoftbodyStickModel.Pbd) { Note(changes, $"{nameof(model)}: {(int)model} -> {d.model}", ref changed); model = d.model; }
            complianceScale = Clamp(nameof(complianceScale), complianceScale, 0f, float.MaxValue, d.complianceScale, changes, ref changed);
            stiffness = Clamp(nameof(stiffness), stiffness, 0f, 1f, d.stiffness, changes, ref changed);
            drag = Clamp(nameof(drag), drag, 0f, 0.99f, d.drag, changes, ref changed);
            gravityScale = Clamp(nameof(gravityScale), gravityScale, -1e6f, 1e6f, d.gravityScale, changes, ref changed);
            maxSpeed = Clamp(nameof(maxSpeed), maxSpeed, 0.001f, 1e6f, d.maxSpeed, changes, ref changed);
            particleRadius = Clamp(nameof(particleRadius), particleRadius, 0f, 1e3f, d.particleRadius, changes, ref changed);
            massScale = Clamp(nameof(massScale), massScale, 0.0001f, 1e6f, d.massScale, changes, ref changed);
            if (updateMode != SoftbodyUpdateMode.FixedUpdate && updateMode != SoftbodyUpdateMode.Update) { Note(changes, $"{nameof(updateMode)}: {(int)updateMode} -> {d.updateMode}", ref changed); updateMode = d.updateMode; }
            if (solverMode != SolverMode.Sequential && solverMode != SolverMode.Colored) { Note(changes, $"{nameof(solverMode)}: {(int)solverMode} -> {d.solverMode}", ref changed); solverMode = d.solverMode; }
            sleepSpeed = Clamp(nameof(sleepSpeed), sleepSpeed, 0f, 1e3f, d.sleepSpeed, changes, ref changed);
            sleepTime = Clamp(nameof(sleepTime), sleepTime, 0f, 1e6f, d.sleepTime, changes, ref changed);
            lodNearDistance = Clamp(nameof(lodNearDistance), lodNearDistance, 0f, 1e7f, d.lodNearDistance, changes, ref changed);
            lodFarDistance = Clamp(nameof(lodFarDistance), lodFarDistance, lodNearDistance, 1e7f, d.lodFarDistance, changes, ref changed);
            lodFarSubsteps = Clamp(nameof(lodFarSubsteps), lodFarSubsteps, 1, MaxSubsteps, changes, ref changed);
            lodInvisibleSubsteps = Clamp(nameof(lodInvisibleSubsteps), lodInvisibleSubsteps, 1, MaxSubsteps, changes, ref changed);
            return changed;
        }

        static void Note(List<string> changes, string change, ref bool changed)
        {
            changed = true;
            changes?.Add(change);
        }

        static int Clamp(string name, int value, int min, int max, List<string> changes, ref bool changed)
        {
            int clamped = math.clamp(value, min, max);
            if (clamped != value) Note(changes, $"{name}: {value} -> {clamped}", ref changed);
            return clamped;
        }

        static float Clamp(string name, float value, float min, float max, float fallback, List<string> changes, ref bool changed)
        {
            float clamped = float.IsNaN(value) || float.IsInfinity(value) ? fallback : math.clamp(value, min, max);
            if (!clamped.Equals(value)) Note(changes, $"{name}: {value} -> {clamped}", ref changed);
            return clamped;
        }

        /// <summary>The core solver settings: these values, gravity = <paramref name="gravity"/> (Physics.gravity) times the scale.</summary>
        public SolverSettings ToSolverSettings(float3 gravity)
        {
            var s = SolverSettings.Default;
            s.Substeps = substeps;
            s.Iterations = iterations;
            s.Drag = drag;
            s.Gravity = gravity * gravityScale;
            s.MaxSpeed = maxSpeed;
            s.Mode = solverMode;
            return s;
        }

        /// <summary>The core sleep settings: <see cref="sleeping"/>, <see cref="sleepSpeed"/> and <see cref="sleepTime"/>, the margins at their defaults.</summary>
        public SleepSettings ToSleepSettings()
        {
            var s = SleepSettings.Default;
            s.Enabled = sleeping;
            s.SpeedThreshold = sleepSpeed;
            s.TimeToSleep = sleepTime;
            return s;
        }

        /// <summary>The core level-of-detail settings from the lod fields.</summary>
        public DetailSettings ToDetailSettings() => new DetailSettings
        {
            Enabled = levelOfDetail,
            NearDistance = lodNearDistance,
            FarDistance = lodFarDistance,
            FarSubsteps = lodFarSubsteps,
            InvisibleSubsteps = lodInvisibleSubsteps,
            FreezeWhenInvisible = freezeWhenInvisible,
        };

        /// <summary>Whether every field of the two settings is equal (exactly; NaN never equals). Allocates nothing.</summary>
        public static bool Same(in SoftbodySettings a, in SoftbodySettings b) =>
            a.substeps == b.substeps && a.iterations == b.iterations && a.model == b.model && a.complianceScale == b.complianceScale &&
            a.stiffness == b.stiffness && a.drag == b.drag && a.gravityScale == b.gravityScale && a.maxSpeed == b.maxSpeed &&
            a.particleRadius == b.particleRadius && a.massScale == b.massScale && a.collisionLayers.value == b.collisionLayers.value &&
            a.selfCollision == b.selfCollision && a.twoWayCoupling == b.twoWayCoupling && a.updateMode == b.updateMode &&
            a.solverMode == b.solverMode && a.sleeping == b.sleeping && a.sleepSpeed == b.sleepSpeed && a.sleepTime == b.sleepTime &&
            a.levelOfDetail == b.levelOfDetail && a.lodNearDistance == b.lodNearDistance && a.lodFarDistance == b.lodFarDistance &&
            a.lodFarSubsteps == b.lodFarSubsteps && a.lodInvisibleSubsteps == b.lodInvisibleSubsteps && a.freezeWhenInvisible == b.freezeWhenInvisible;

        /// <summary>The collision settings: two-way coupling, and a default radius from <see cref="particleRadius"/> when set.</summary>
        public CollisionSettings ToCollisionSettings()
        {
            var c = CollisionSettings.Default;
            c.TwoWayCoupling = twoWayCoupling;
            if (particleRadius > 0f) c.DefaultRadius = particleRadius;
            return c;
        }

        /// <summary>A particle of the graph with the mass scale and radius applied.</summary>
        public Particle Apply(Particle p)
        {
            p.Mass *= massScale;
            if (particleRadius > 0f) p.Radius = particleRadius;
            return p;
        }

        /// <summary>A stick of the graph with the model override applied (dampers and broken sticks stay as they are).</summary>
        public Stick Apply(Stick s)
        {
            if (s.Model == StickModel.Damper) return s;
            switch (model)
            {
                case SoftbodyStickModel.Xpbd:
                    if (s.Model == StickModel.Pbd) s.Compliance = 0f;
                    s.Model = StickModel.Xpbd;
                    s.Compliance *= complianceScale;
                    break;
                case SoftbodyStickModel.Pbd:
                    s.Model = StickModel.Pbd;
                    s.Stiffness = stiffness;
                    break;
                default:
                    if (s.Model == StickModel.Xpbd) s.Compliance *= complianceScale;
                    break;
            }
            return s;
        }
    }
}
