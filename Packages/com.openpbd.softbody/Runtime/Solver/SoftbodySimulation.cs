using System;
using System.Collections.Generic;
using OpenPbd.Constraints;
using OpenPbd.Dynamics;
using Unity.Collections;
using Unity.Jobs;
using Unity.Jobs.LowLevel.Unsafe;
using Unity.Mathematics;

namespace OpenPbd.Solver
{
    /// <summary>
    /// The plain C# core a Softbody drives: each frame splits dt into substeps; each substep predicts displacements with
    /// time-corrected Verlet, clears the XPBD multipliers, runs the Gauss-Seidel iterations, each projecting the sticks,
    /// then every added <see cref="IConstraintSolver"/>, then the pins, lets sticks past their limits yield or break
    /// (<see cref="StickLimit"/>), and commits the displacements to positions and velocities. External forces are cleared after the frame.
    /// Before each frame the system's local frame is re-centred if the body travelled far (<see cref="VerletParticleSystem.Recenter"/>).
    /// </summary>
    public sealed class SoftbodySimulation : IDisposable
    {
        readonly List<IConstraintSolver> m_Solvers = new List<IConstraintSolver>();
        readonly List<IDisposable> m_Owned = new List<IDisposable>();
        readonly bool m_OwnsSystem;
        SolverSettings m_Settings;

        /// <summary>
        /// Takes over <paramref name="system"/> (disposed with the simulation when <paramref name="ownsSystem"/>). The
        /// simulation holds native memory of its own: dispose it either way.
        /// </summary>
        public SoftbodySimulation(VerletParticleSystem system, SolverSettings settings, bool ownsSystem = true)
        {
            System = system ?? throw new ArgumentNullException(nameof(system));
            m_OwnsSystem = ownsSystem;
            settings.Validate();
            m_Settings = settings;
            System.OrderSticks(settings.Mode);
            m_Solvers.Add(new StickSolver());
            m_Solvers.Add(new PinSolver());
            m_Summary = new NativeArray<ParticleSummary>(1, Allocator.Persistent);
            Summarize(ParticleSummary.Of(System.Positions.AsReadOnly(), System.Velocities.AsReadOnly(), System.Radii.AsReadOnly(), 0f));
        }

        NativeArray<ParticleSummary> m_Summary; // written by the step's last job, read by EndStep
        float m_BoundsRadius;

        /// <summary>The radius (m) a particle counts with at least in <see cref="StepBounds"/> (a body's default collision radius); 0 at first.</summary>
        public float BoundsRadius
        {
            get => m_BoundsRadius;
            set
            {
                if (!(value >= 0f && value < float.PositiveInfinity)) throw new ArgumentException($"BoundsRadius must be finite and >= 0, got {value}", nameof(value));
                m_BoundsRadius = value;
            }
        }

        /// <summary>
        /// The particles' bounds in world coordinates, each grown by its radius (at least <see cref="BoundsRadius"/>), at the
        /// end of the last step's jobs (<see cref="EndStep"/>; at construction before it, with radius 0), moved with
        /// <see cref="ShiftOrigin"/>. Computed by the step's last job, not by the main thread: changes made to the particles
        /// after the jobs (by a <see cref="StickBroken"/> handler, or between steps) are not in it.
        /// </summary>
        public WorldBounds StepBounds { get; private set; }

        /// <summary>The largest particle speed (m/s) at the end of the last step, as <see cref="StepBounds"/> (+infinity if a velocity is not finite).</summary>
        public float StepMaxSpeed { get; private set; }

        void Summarize(in ParticleSummary summary)
        {
            StepBounds = summary.World(System.Origin);
            StepMaxSpeed = summary.MaxSpeed;
        }

        /// <summary>The step's summary job after <paramref name="dependsOn"/> (the last substep's last phase).</summary>
        JobHandle ScheduleSummary(JobHandle dependsOn) =>
            new SummarizeParticlesJob { Positions = System.Positions, Velocities = System.Velocities, Radii = System.Radii, DefaultRadius = m_BoundsRadius, Summary = m_Summary }
                .Schedule(dependsOn);

        public VerletParticleSystem System { get; }

        /// <summary>The solver parameters; setting them validates them (ArgumentException) and re-orders sticks for a new mode.</summary>
        public SolverSettings Settings
        {
            get => m_Settings;
            set
            {
                if (m_Stepping) throw new InvalidOperationException("the settings cannot change while a frame is being stepped (between BeginStep and EndStep)");
                value.Validate();
                bool reorder = value.Mode != m_Settings.Mode;
                m_Settings = value;
                if (reorder) System.OrderSticks(value.Mode);
            }
        }

        /// <summary>
        /// The length of the last substep (s); particle velocity is (x - x_prev) / PreviousSubstep, the mean velocity over
        /// it. 0 before the first step: there is no last substep yet, and the stored velocity is the instantaneous one
        /// (the mean over no time), so the first substep predicts x + v h + a h^2 / 2 (see <see cref="VerletIntegration"/>).
        /// </summary>
        public float PreviousSubstep { get; private set; }

        /// <summary>Simulated time (s).</summary>
        public double Time { get; private set; }

        /// <summary>Frames stepped.</summary>
        public int Frame { get; private set; }

        /// <summary>Plasticity and breaking passes run (one per substep of a frame in which some stick could yield): work counted, for tests.</summary>
        public int PlasticityPasses { get; private set; }

        /// <summary>Frames scheduled as one job (<see cref="StepsFrameAsOneJob"/>): work counted, for tests.</summary>
        public int FramesAsOneJob { get; private set; }

        /// <summary>
        /// Gives particle <paramref name="index"/> the instantaneous velocity <paramref name="velocity"/> (m/s) now, started
        /// consistently for Verlet under gravity: the stored mean velocity of the last substep h = <see cref="PreviousSubstep"/>
        /// is v - g h / 2 (x_prev = x - v h + g h^2 / 2), so a free particle follows x0 + v t + g t^2 / 2 exactly. Before
        /// the first step h = 0 and the stored velocity is v itself.
        /// </summary>
        public void SetVelocity(int index, float3 velocity)
        {
            Check.Index(index, System.ParticleCount, nameof(index));
            Check.Finite(velocity, nameof(velocity));
            System.Velocities[index] = velocity - m_Settings.Gravity * (0.5f * PreviousSubstep);
        }

        /// <summary>Adds the impulse <paramref name="impulse"/> (N s) to particle <paramref name="index"/> now: its velocity changes by J / m (a pinned particle does not move).</summary>
        public void AddImpulse(int index, float3 impulse)
        {
            Check.Index(index, System.ParticleCount, nameof(index));
            Check.Finite(impulse, nameof(impulse));
            System.Velocities[index] += impulse * System.InverseMasses[index];
        }

        /// <summary>
        /// Releases particle <paramref name="index"/>'s pin (see <see cref="VerletParticleSystem.RemovePin"/>): it leaves with
        /// the pin's velocity as its instantaneous velocity (<see cref="SetVelocity"/>), so a particle released from rest
        /// falls exactly as g t^2 / 2. Returns whether it was pinned.
        /// </summary>
        public bool RemovePin(int index)
        {
            if (!System.RemovePin(index)) return false;
            SetVelocity(index, System.Velocities[index]);
            return true;
        }

        /// <summary>
        /// Raised after a frame for each stick that broke in it, once per stick, with the stick's id (its index as added,
        /// <see cref="Stick.Id"/>).
        /// </summary>
        public event Action<int> StickBroken;

        bool[] m_ReportedBroken;

        void ReportBrokenSticks()
        {
            if (!System.HasStickLimits || StickBroken == null) return;
            if (m_ReportedBroken == null) m_ReportedBroken = new bool[System.StickCount];
            for (int slot = 0; slot < System.StickCount; slot++)
            {
                Stick s = System.Sticks[slot];
                if (s.Kind != StickKind.Broken || m_ReportedBroken[s.Id]) continue;
                m_ReportedBroken[s.Id] = true;
                StickBroken(s.Id);
            }
        }

        /// <summary>
        /// The Verlet velocity (x - x_prev) / h: the mean velocity over the last substep h = <see cref="PreviousSubstep"/>
        /// (m/s), which is the velocity at <see cref="Time"/> - h / 2; before the first step, the instantaneous velocity.
        /// </summary>
        public float3 Velocity(int index)
        {
            Check.Index(index, System.ParticleCount, nameof(index));
            return System.Velocities[index];
        }

        /// <summary>
        /// Adds a constraint kind, projected after the sticks and before the pins in each iteration; an
        /// <paramref name="owned"/> solver is disposed with the simulation.
        /// </summary>
        public void AddConstraintSolver(IConstraintSolver solver, bool owned = false)
        {
            if (solver == null) throw new ArgumentNullException(nameof(solver));
            m_Solvers.Insert(m_Solvers.Count - 1, solver);
            if (owned && solver is IDisposable disposable) m_Owned.Add(disposable);
        }

        /// <summary>Removes an added solver (disposing it when it was added as owned); returns whether it was there.</summary>
        public bool RemoveConstraintSolver(IConstraintSolver solver)
        {
            if (solver is StickSolver || solver is PinSolver || !m_Solvers.Remove(solver)) return false;
            if (solver is IDisposable disposable && m_Owned.Remove(disposable)) disposable.Dispose();
            return true;
        }

        /// <summary>The added solver of type <typeparamref name="T"/>, or null.</summary>
        public T GetConstraintSolver<T>() where T : class, IConstraintSolver
        {
            foreach (var solver in m_Solvers) if (solver is T t) return t;
            return null;
        }

        /// <summary>
        /// Floating origin: the whole world moved by <paramref name="worldShift"/> (m), this body and its colliders with it.
        /// The body's local state and its colliders' poses relative to it are untouched, so the motion goes on without a jump.
        /// </summary>
        public void ShiftOrigin(double3 worldShift)
        {
            System.ShiftOrigin(worldShift);
            StepBounds = StepBounds.Moved(worldShift);
            foreach (var solver in m_Solvers)
                if (solver is IFloatingOrigin world) world.ShiftOrigin(worldShift);
        }

        /// <summary>Steps one frame of <see cref="SolverSettings.Dt"/>.</summary>
        public FrameStep Step() => Step(m_Settings.Dt);

        /// <summary>
        /// Steps one frame of <paramref name="dt"/> seconds (positive and finite, else ArgumentException): <see cref="BeginStep"/>,
        /// every substep's jobs (<see cref="ScheduleSubsteps"/>), one wait for them, <see cref="EndStep"/>.
        /// </summary>
        public FrameStep Step(float dt)
        {
            FrameStep step = BeginStep(dt);
            JobHandle handle;
            try
            {
                handle = ScheduleSubsteps(default);
            }
            catch
            {
                CancelStep();
                throw;
            }
            handle.Complete();
            EndStep();
            return step;
        }

        FrameStep m_Step;
        SubstepContext m_Context;
        JobHandle m_Scheduled; // the last phase scheduled this frame (each depends on the one before)
        bool m_Plastic, m_Stepping;
        int m_Substep;

        /// <summary>How the frame begun last (<see cref="BeginStep"/>) is split.</summary>
        public FrameStep CurrentStep => m_Step;

        /// <summary>Substeps of the current frame scheduled so far (all of them once <see cref="CurrentStep"/>.Substeps are).</summary>
        public int ScheduledSubsteps => m_Substep;

        /// <summary>Whether a frame was begun (<see cref="BeginStep"/>) and not yet ended (<see cref="EndStep"/>).</summary>
        public bool IsStepping => m_Stepping;

        /// <summary>
        /// Begins a frame of <paramref name="dt"/> seconds on the main thread, scheduling nothing: re-centres the local
        /// frame, splits the frame into at least <paramref name="minSubsteps"/> substeps (more if the settings ask; a
        /// <see cref="SimulationWorld"/> steps bodies in contact with the same substeps), and calls each solver's BeginFrame.
        /// Then schedule the substeps in order (<see cref="ScheduleSubstep"/>, or its three phases), complete them, and call
        /// <see cref="EndStep"/>; the system's arrays belong to the jobs until then.
        /// </summary>
        public FrameStep BeginStep(float dt, int minSubsteps = 0)
        {
            Check.Positive(dt, nameof(dt));
            if (m_Stepping) throw new InvalidOperationException("BeginStep was called twice: end the frame begun first with EndStep");
            System.Recenter();
            SolverSettings settings = m_Settings;
            settings.Substeps = math.max(settings.Substeps, minSubsteps);
            m_Step = Plan(dt, settings);
            foreach (var solver in m_Solvers) solver.BeginFrame(System, m_Step.SimulatedDt);
            m_Context = new SubstepContext
            {
                H = m_Step.H,
                InvH = 1f / m_Step.H,
                Iterations = m_Settings.Iterations,
                Gravity = m_Settings.Gravity,
                CorrectPbdStiffness = m_Settings.CorrectPbdStiffness,
                Mode = m_Settings.Mode,
            };
            m_Plastic = StickPlasticity.CanYield(System.StickLimits.AsReadOnly(), System.Sticks.AsReadOnly()); // no stick can yield: no pass
            if (m_Plastic) PlasticityPasses += m_Step.Substeps;
            m_Substep = 0;
            m_Scheduled = default;
            m_Stepping = true;
            return m_Step;
        }

        /// <summary>
        /// Schedules every substep of the frame not yet scheduled, each whole, after <paramref name="dependsOn"/>: as one
        /// job (<see cref="StepFrameJob"/>) when none was scheduled yet and <see cref="StepsFrameAsOneJob"/>.
        /// </summary>
        public JobHandle ScheduleSubsteps(JobHandle dependsOn)
        {
            RequireStepping();
            if (m_Substep == 0 && StepsFrameAsOneJob) return ScheduleFrame(dependsOn);
            JobHandle handle = dependsOn;
            while (m_Substep < m_Step.Substeps) handle = ScheduleSubstep(handle);
            return handle;
        }

        /// <summary>
        /// Whether the frame begun (<see cref="BeginStep"/>) would run as a chain of one-thread jobs anyway, so that
        /// <see cref="ScheduleSubsteps"/> schedules it as one job with the same result: every particle and stick fits one
        /// work item (<see cref="ParticleBatch"/>), the sticks are swept in one job (sequential mode, or
        /// <see cref="StickSolver.UsesOneJob"/>), and every added solver is idle this frame (<see cref="IIdleSolver"/>).
        /// </summary>
        public bool StepsFrameAsOneJob
        {
            get
            {
                if (System.ParticleCount > ParticleBatch || System.StickCount > ParticleBatch) return false;
                var sticks = (StickSolver)m_Solvers[0];
                if (m_Settings.Mode == SolverMode.Colored && !StickSolver.UsesOneJob(sticks.Scheduling, System.StickCount, JobsUtility.JobWorkerCount)) return false;
                for (int k = 1; k < m_Solvers.Count - 1; k++)
                    if (!(m_Solvers[k] is IIdleSolver idle && idle.IsIdle)) return false;
                return true;
            }
        }

        /// <summary>The whole frame as one <see cref="StepFrameJob"/>.</summary>
        JobHandle ScheduleFrame(JobHandle dependsOn)
        {
            m_Context.HPrevious = PreviousSubstep;
            m_Context.Time = 0f;
            var frame = new StepFrameJob
            {
                Positions = System.Positions,
                Velocities = System.Velocities,
                Displacements = System.Displacements,
                Forces = System.Forces,
                InverseMasses = System.InverseMasses,
                Sticks = System.Sticks,
                Lambdas = System.Lambdas,
                BatchStarts = System.BatchStartSlots,
                Pins = System.Pins,
                Limits = System.StickLimits,
                First = m_Context,
                Substeps = m_Step.Substeps,
                Drag = m_Settings.Drag,
                MaxSpeed = m_Settings.MaxSpeed,
                LastBatchIsSequential = System.LastBatchIsSequential,
                Plastic = m_Plastic,
                Radii = System.Radii,
                SummaryRadius = m_BoundsRadius,
                Summary = m_Summary,
            };
            m_Scheduled = frame.Schedule(dependsOn);
            FramesAsOneJob++;
            PreviousSubstep = m_Step.H;
            m_Substep = m_Step.Substeps;
            return m_Scheduled;
        }

        /// <summary>Schedules the next substep whole after <paramref name="dependsOn"/>: predict, the iterations, commit.</summary>
        public JobHandle ScheduleSubstep(JobHandle dependsOn)
        {
            JobHandle handle = SchedulePredict(dependsOn);
            for (int it = 0; it < m_Settings.Iterations; it++) handle = ScheduleIteration(handle);
            return ScheduleCommit(handle);
        }

        /// <summary>The next substep's first phase: Verlet prediction of the displacements, and the XPBD multipliers cleared.</summary>
        public JobHandle SchedulePredict(JobHandle dependsOn)
        {
            RequireStepping();
            if (m_Substep >= m_Step.Substeps) throw new InvalidOperationException($"all {m_Step.Substeps} substeps of the frame were scheduled");
            m_Context.HPrevious = PreviousSubstep;
            m_Context.Time = m_Substep * m_Step.H;
            var integrate = new IntegrateJob
            {
                Velocities = System.Velocities,
                Displacements = System.Displacements,
                Forces = System.Forces,
                InverseMasses = System.InverseMasses,
                Context = m_Context,
                Drag = m_Settings.Drag,
                MaxSpeed = m_Settings.MaxSpeed,
            };
            JobHandle handle = integrate.Schedule(System.ParticleCount, ParticleBatch, dependsOn);
            return m_Scheduled = new ClearLambdasJob { Lambdas = System.Lambdas }.Schedule(handle);
        }

        /// <summary>One Gauss-Seidel iteration of the substep: the sticks, each added solver, then the pins.</summary>
        public JobHandle ScheduleIteration(JobHandle dependsOn)
        {
            RequireStepping();
            JobHandle handle = dependsOn;
            foreach (var solver in m_Solvers) m_Scheduled = handle = solver.Schedule(System, m_Context, handle);
            return handle;
        }

        /// <summary>The substep's last phase: sticks yield or break, the displacements are committed, the velocity passes run.</summary>
        public JobHandle ScheduleCommit(JobHandle dependsOn)
        {
            RequireStepping();
            JobHandle handle = dependsOn;
            if (m_Plastic)
                handle = new PlasticityJob
                {
                    Positions = System.Positions,
                    Displacements = System.Displacements,
                    Lambdas = System.Lambdas,
                    Limits = System.StickLimits,
                    Sticks = System.Sticks,
                    InvH = m_Context.InvH,
                }.Schedule(System.StickCount, ParticleBatch, handle);
            handle = new CommitJob { Positions = System.Positions, Velocities = System.Velocities, Displacements = System.Displacements, H = m_Step.H }
                .Schedule(System.ParticleCount, ParticleBatch, handle);
            foreach (var solver in m_Solvers) handle = solver.ScheduleVelocityPass(System, m_Context, handle);
            m_Scheduled = handle;
            if (m_Substep + 1 == m_Step.Substeps) m_Scheduled = handle = ScheduleSummary(handle); // after every pass that moves particles
            PreviousSubstep = m_Step.H;
            m_Substep++;
            return handle;
        }

        /// <summary>
        /// Ends the frame begun by <see cref="BeginStep"/>, once every substep was scheduled and its jobs completed:
        /// <see cref="StepBounds"/> and <see cref="StepMaxSpeed"/> from the last job, each solver's EndFrame, the external
        /// forces cleared, time advanced, broken sticks reported.
        /// </summary>
        public FrameStep EndStep()
        {
            RequireStepping();
            if (m_Substep != m_Step.Substeps) throw new InvalidOperationException($"{m_Substep} of the frame's {m_Step.Substeps} substeps were scheduled");
            m_Stepping = false;
            m_Scheduled.Complete(); // already complete when the caller waited, as it must
            m_Scheduled = default;
            Summarize(m_Summary[0]);
            foreach (var solver in m_Solvers) solver.EndFrame(System, m_Step.SimulatedDt);
            for (int i = 0; i < System.ParticleCount; i++) System.Forces[i] = float3.zero;
            Time += m_Step.SimulatedDt;
            Frame++;
            ReportBrokenSticks();
            return m_Step;
        }

        /// <summary>
        /// Abandons the frame begun by <see cref="BeginStep"/> when scheduling it failed (an exception): completes the jobs
        /// its phases scheduled, keeps the substeps already scheduled, and advances neither time nor the frame count (the
        /// forces stay for the next frame). A <see cref="SimulationWorld"/> completes the jobs it scheduled between bodies
        /// first. Does nothing when no frame was begun.
        /// </summary>
        public void CancelStep()
        {
            if (!m_Stepping) return;
            m_Stepping = false;
            m_Scheduled.Complete();
            m_Scheduled = default;
        }

        /// <summary>Particles (or sticks) per work item of the per-particle jobs.</summary>
        const int ParticleBatch = 1024;

        void RequireStepping()
        {
            if (!m_Stepping) throw new InvalidOperationException("no frame was begun: call BeginStep first");
        }

        /// <summary>How a frame of <paramref name="dt"/> is split (see <see cref="SolverSettings"/>).</summary>
        public static FrameStep Plan(float dt, SolverSettings settings)
        {
            bool clamped = dt > settings.MaxFrameDt;
            float simulated = clamped ? settings.MaxFrameDt : dt;
            int substeps = math.max(settings.Substeps, (int)math.ceil(simulated / settings.MaxSubstepDt - 1e-4f));
            return new FrameStep { SimulatedDt = simulated, Substeps = substeps, H = simulated / substeps, Clamped = clamped };
        }

        /// <summary>Completes a frame still being stepped (<see cref="CancelStep"/>), then disposes the owned solvers, the system if owned, and the simulation's own native memory.</summary>
        public void Dispose()
        {
            CancelStep(); // its jobs may still hold the arrays
            foreach (var owned in m_Owned) owned.Dispose();
            m_Owned.Clear();
            if (m_Summary.IsCreated) m_Summary.Dispose();
            if (m_OwnsSystem) System.Dispose();
        }
    }
}
