using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.IO;
using System.Linq;
using OpenPbd.Collision;
using OpenPbd.Diagnostics;
using OpenPbd.Dynamics;
using OpenPbd.IO;
using OpenPbd.Solver;
using Unity.Mathematics;

namespace OpenPbd.Cli.Report
{
    /// <summary>
    /// A scene of <c>bench report</c>: a particle graph with its colliders, run for <see cref="Frames"/> frames of 1/60 s
    /// at each setting of the sweep, and an error against a named reference. The PBD variant of a scene has the same
    /// sticks with model PBD and the stiffness k = 1 / (1 + alpha / ((wa + wb) h0^2)) that makes one PBD projection equal
    /// one XPBD projection of compliance alpha at h0 = 1/600 s (the defaults: 60 Hz, 10 substeps, 1 iteration); rigid
    /// sticks (alpha = 0) get k = 1, so rigid scenes run the same projections in both models. Dampers stay dampers.
    /// </summary>
    public abstract class BenchScene
    {
        public const float Dt = 1f / 60f;
        public const float MatchedSubstep = 1f / 600f;

        public string Name, Kind, ErrorName;
        /// <summary>What the error is measured against (analytic, or the converged run and how it was found).</summary>
        public string Reference;
        public int Frames;
        public float3 Gravity = new float3(0f, -9.81f, 0f);
        /// <summary>Set when the scene cannot run here (the JBeam corpus is absent): the report says so and skips it.</summary>
        public string SkipReason;

        protected readonly List<Particle> Particles = new List<Particle>();
        protected readonly List<Stick> Sticks = new List<Stick>();
        protected readonly List<Pin> Pins = new List<Pin>();
        protected readonly List<StickLimit> Limits = new List<StickLimit>();
        protected readonly List<ColliderShape> Colliders = new List<ColliderShape>();

        /// <summary>The reference's own uncertainty (relative): errors below it are not resolved and count as equal.</summary>
        public double Floor;

        public int ParticleCount => Particles.Count;
        public int StickCount => Sticks.Count;

        /// <summary>A new simulation of the scene with <paramref name="model"/> ("PBD" or "XPBD"); the caller disposes it.</summary>
        public SoftbodySimulation Create(string model, int substeps, int iterations, SolverMode mode = SolverMode.Sequential)
        {
            var sticks = model == "PBD" ? PbdSticks() : Sticks;
            var system = new VerletParticleSystem(Particles, sticks, Pins, Limits.Count > 0 ? Limits : null);
            var settings = SolverSettings.Default;
            settings.Dt = Dt;
            settings.Substeps = substeps;
            settings.Iterations = iterations;
            settings.Gravity = Gravity;
            settings.MaxSpeed = 1e4f;
            settings.Mode = mode;
            var sim = new SoftbodySimulation(system, settings);
            if (Colliders.Count > 0) sim.AddConstraintSolver(new CollisionSolver(Colliders, CollisionSettings.Default), true);
            for (int i = 0; i < Particles.Count; i++) sim.SetVelocity(i, Particles[i].Velocity);
            return sim;
        }

        /// <summary>The sticks with model PBD and the matched stiffness (see the class).</summary>
        public List<Stick> PbdSticks()
        {
            var pinned = new HashSet<int>(Pins.Select(p => p.Particle));
            float W(int i) => pinned.Contains(i) ? 0f : 1f / Particles[i].Mass;
            var result = new List<Stick>(Sticks.Count);
            foreach (var s in Sticks)
            {
                var t = s;
                if (s.Model == StickModel.Xpbd)
                {
                    float w = W(s.A) + W(s.B);
                    t.Model = StickModel.Pbd;
                    t.Stiffness = w > 0f ? 1f / (1f + s.Compliance / (w * MatchedSubstep * MatchedSubstep)) : 1f;
                }
                result.Add(t);
            }
            return result;
        }

        /// <summary>Called after each frame with the simulated time (s).</summary>
        protected virtual void Observe(SoftbodySimulation sim, double time) { }

        /// <summary>Resets what <see cref="Observe"/> gathers, before a run.</summary>
        protected virtual void BeginRun() { }

        /// <summary>The run's error from its final positions (and what it observed).</summary>
        protected abstract double Error(float3[] final);

        /// <summary>
        /// One run: <see cref="Frames"/> frames, each timed; the median ms per frame over the frames after the first
        /// <see cref="WarmUpFrames"/>, over <paramref name="repeats"/> repetitions (the state is deterministic, only the
        /// clock varies). Returns the run with its error; <paramref name="final"/> gets the final positions.
        /// </summary>
        public BenchRun Run(string model, int substeps, int iterations, int repeats, out float3[] final)
        {
            var times = new List<double>();
            final = null;
            double error = double.NaN, drift = double.NaN;
            var clock = new Stopwatch();
            for (int r = 0; r < repeats; r++)
            {
                var wall = Stopwatch.StartNew();
                using var sim = Create(model, substeps, iterations);
                BeginRun();
                var start = Energy.Measure(sim.System, Gravity, sim.PreviousSubstep);
                for (int f = 0; f < Frames; f++)
                {
                    clock.Restart();
                    sim.Step();
                    clock.Stop();
                    if (f >= WarmUpFrames) times.Add(clock.Elapsed.TotalMilliseconds);
                    Observe(sim, sim.Time);
                }
                if (r == 0)
                {
                    final = Positions(sim.System);
                    error = Error(final);
                    drift = BenchErrors.EnergyDrift(start.Total, Energy.Measure(sim.System, Gravity, sim.PreviousSubstep).Total);
                }
                if (wall.Elapsed.TotalSeconds > 1.0) break; // an expensive run has enough frames to time already
            }
            return new BenchRun
            {
                Scene = Name, Kind = Kind, Model = model, Substeps = substeps, Iterations = iterations,
                Frames = Frames, TimedFrames = times.Count, Particles = ParticleCount, Sticks = StickCount,
                MsPerFrame = BenchTiming.Median(times),
                Error = error, EnergyDrift = drift, Floor = Floor,
            };
        }

        public int WarmUpFrames => Math.Min(5, Frames / 4);

        public static float3[] Positions(VerletParticleSystem system)
        {
            var p = new float3[system.ParticleCount];
            for (int i = 0; i < p.Length; i++) p[i] = system.Positions[i];
            return p;
        }

        /// <summary>Converges the reference of a scene that has no analytic one (see <see cref="ConvergedScene"/>).</summary>
        public virtual void PrepareReference(bool quick, TextWriter log) { }

        protected static Stick Rod(int a, int b, float rest, float compliance = 0f, float damping = 0f) =>
            new Stick { A = a, B = b, RestLength = rest, Compliance = compliance, Damping = damping, Model = StickModel.Xpbd, Stiffness = 1f, Id = 0 };
    }

    /// <summary>
    /// The hanging chain of Macklin et al. 2019 ("Small Steps in Physics Simulation"): 20 particles of 1 kg, 0.1 m rigid
    /// links, the top one pinned, hanging at rest under g = 10 m/s^2 (so the top link carries 19 x 1 kg x 10 = 190 N),
    /// the last particle 1, 1000 or 100000 times heavier. The error is the chain's stretch after 2 s, (length - rest) /
    /// rest, a constraint violation whose analytic answer for inextensible links is 0.
    /// </summary>
    public sealed class ChainScene : BenchScene
    {
        public const int Count = 20;
        public const float Spacing = 0.1f;

        public ChainScene(float endMassRatio)
        {
            Name = endMassRatio == 1f ? "chain 1:1" : $"chain 1:{endMassRatio:0}";
            Kind = endMassRatio == 1f ? "chain" : "chain with a heavy end mass";
            ErrorName = "stretch (L - L0) / L0 after 2 s";
            Reference = "analytic: inextensible links, stretch 0 (top link force 190 N with end mass 1 kg)";
            Frames = 120;
            Gravity = new float3(0f, -10f, 0f);
            for (int i = 0; i < Count; i++)
                Particles.Add(new Particle { Position = new float3(0f, -Spacing * i, 0f), Mass = i == Count - 1 ? endMassRatio : 1f });
            for (int i = 0; i + 1 < Count; i++) Sticks.Add(Rod(i, i + 1, Spacing));
            Pins.Add(new Pin { Particle = 0, Anchor = float3.zero });
        }

        protected override double Error(float3[] final) => BenchErrors.ChainStretch(final, Spacing);
    }

    /// <summary>
    /// The XPBD oscillator: a 1 kg particle on an XPBD stick of compliance 1e-2 m/N (k = 100 N/m) and rest 1 m from a
    /// pin, released from 1.5 m without gravity. The error is the relative error of the period measured from the
    /// rest-length crossings over 5 periods, against the analytic 2 pi sqrt(m alpha) = 0.6283 s (XPBD's implicit Euler
    /// lengthens it to 2 pi h / atan(omega h)).
    /// </summary>
    public sealed class OscillatorScene : PeriodScene
    {
        public const float Compliance = 1e-2f, Mass = 1f;
        public static double Period => 2.0 * Math.PI * Math.Sqrt(Mass * Compliance);

        public OscillatorScene()
        {
            Name = "oscillator";
            Kind = "stiff spring";
            ErrorName = "period error |T - T0| / T0 over 5 periods";
            Reference = $"analytic: T0 = 2 pi sqrt(m alpha) = {Period:F4} s";
            Frames = (int)Math.Ceiling(5.25 * Period / Dt);
            Gravity = float3.zero;
            Particles.Add(new Particle { Position = float3.zero, Mass = 1f });
            Particles.Add(new Particle { Position = new float3(1.5f, 0f, 0f), Mass = Mass });
            Sticks.Add(Rod(0, 1, 1f, Compliance));
            Pins.Add(new Pin { Particle = 0, Anchor = float3.zero });
        }

        protected override double AnalyticPeriod => Period;
        protected override double StartCoordinate => 0.5; // released at 1.5 m

        /// <summary>The stick's stretch x - 1 m: its zero crossings are the rest-length crossings.</summary>
        protected override double Coordinate(SoftbodySimulation sim) => sim.System.Positions[1].x - 1.0;
    }

    /// <summary>
    /// A scene whose error is the relative error of a period measured from the zero crossings of one coordinate
    /// (<see cref="BenchErrors.CrossingTime"/>, <see cref="BenchErrors.PeriodFromCrossings"/>) against an analytic period.
    /// </summary>
    public abstract class PeriodScene : BenchScene
    {
        readonly List<double> m_Crossings = new List<double>();
        double m_Previous, m_PreviousTime;

        protected abstract double AnalyticPeriod { get; }

        /// <summary>The coordinate whose zero crossings mark the half periods.</summary>
        protected abstract double Coordinate(SoftbodySimulation sim);

        /// <summary>The coordinate at the release (time 0).</summary>
        protected abstract double StartCoordinate { get; }

        protected override void BeginRun()
        {
            m_Crossings.Clear();
            m_Previous = StartCoordinate;
            m_PreviousTime = 0;
        }

        protected override void Observe(SoftbodySimulation sim, double time)
        {
            double x = Coordinate(sim);
            double t = BenchErrors.CrossingTime(m_PreviousTime, m_Previous, time, x);
            if (!double.IsNaN(t)) m_Crossings.Add(t);
            m_Previous = x;
            m_PreviousTime = time;
        }

        protected override double Error(float3[] final) => BenchErrors.Relative(BenchErrors.PeriodFromCrossings(m_Crossings), AnalyticPeriod);
    }

    /// <summary>
    /// The large-amplitude pendulum: a 1 kg bob on a rigid 1 m stick, released from rest at 90 degrees (horizontal) under
    /// g = 9.81. The error is the relative error of the period measured from the bottom crossings over two periods
    /// against the analytic T = 1.180341 x 2 pi sqrt(L / g) = 2.3678 s.
    /// </summary>
    public sealed class PendulumScene : PeriodScene
    {
        public static double Period => BenchErrors.PendulumRatio90 * BenchErrors.SmallAmplitudePeriod(1.0, 9.81);

        public PendulumScene()
        {
            Name = "pendulum 90 deg";
            Kind = "pendulum";
            ErrorName = "period error |T - T90| / T90 over 2 periods";
            Reference = $"analytic: T90 = 1.180341 x 2 pi sqrt(L / g) = {Period:F4} s";
            Frames = (int)Math.Ceiling(1.9 * Period / Dt);
            Particles.Add(new Particle { Position = float3.zero, Mass = 1f });
            Particles.Add(new Particle { Position = new float3(1f, 0f, 0f), Mass = 1f });
            Sticks.Add(Rod(0, 1, 1f));
            Pins.Add(new Pin { Particle = 0, Anchor = float3.zero });
        }

        protected override double AnalyticPeriod => Period;
        protected override double StartCoordinate => 1.0; // released horizontal, x = L

        /// <summary>The bob's x: its zero crossings are the bottom crossings.</summary>
        protected override double Coordinate(SoftbodySimulation sim) => sim.System.Positions[1].x;
    }

    /// <summary>
    /// A scene with no analytic answer: its reference is the same scene run to convergence, XPBD with 1 iteration and
    /// substeps doubled from <see cref="ReferenceStart"/> until the final positions change by less than the tolerance
    /// (RMS over particles, relative to the body's size). The error is the RMS distance of the final positions to the
    /// reference's, relative to the body's size (the diagonal of its bounds at the start).
    /// </summary>
    public abstract class ConvergedScene : BenchScene
    {
        float3[] m_Reference;
        double m_Size;

        public int ReferenceStart = 50, ReferenceMax = 800;

        /// <summary>The tolerance of the convergence: a doubling of the substeps that changes the positions by less (relative to the size).</summary>
        public const double ReferenceTolerance = 1e-3;

        protected void Init()
        {
            m_Size = BenchErrors.BoundsDiagonal(Particles.Select(p => p.Position).ToList());
            ErrorName = $"RMS position error after {Frames * Dt:0.##} s / body size ({m_Size:0.##} m)";
        }

        public override void PrepareReference(bool quick, TextWriter log)
        {
            double tolerance = ReferenceTolerance;
            int max = quick ? Math.Min(ReferenceMax, 400) : ReferenceMax;
            int substeps = ReferenceStart;
            Run("XPBD", substeps, 1, 1, out var previous);
            double best = double.PositiveInfinity;
            int bestSubsteps = substeps;
            float3[] bestState = previous;
            while (substeps < max)
            {
                substeps *= 2;
                Run("XPBD", substeps, 1, 1, out var next);
                double change = BenchErrors.RelativePosition(next, previous, m_Size);
                log?.WriteLine($"  {Name}: reference {substeps} substeps, change {change:G3}");
                previous = next;
                if (change < best)
                {
                    best = change;
                    bestSubsteps = substeps;
                    bestState = next;
                }
                if (change < tolerance) break;
            }
            m_Reference = bestState;
            Floor = best;
            Reference = best < tolerance
                ? $"converged: XPBD, 1 iteration, {bestSubsteps} substeps (doubling the substeps to it changed the positions by {best:G2} of the size, below the tolerance {tolerance:G1})"
                : $"converged only to {best:G2} of the size (tolerance {tolerance:G1}): XPBD, 1 iteration, {bestSubsteps} substeps, the smallest change of a doubling from {ReferenceStart} to {max} substeps; errors below it are not resolved";
        }

        protected override double Error(float3[] final) =>
            m_Reference == null ? double.NaN : BenchErrors.RelativePosition(final, m_Reference, m_Size);
    }

    /// <summary>
    /// A G x G cloth, 1 m square (G = 64, 16 in --quick), horizontal and pinned at two corners of one edge, with structural
    /// and shear XPBD sticks of compliance 1e-4 m/N and 0.41 kg in all, swinging down for 1 s.
    /// </summary>
    public sealed class ClothScene : ConvergedScene
    {
        public ClothScene(int g)
        {
            Name = $"cloth {g}x{g}";
            Kind = "cloth";
            Frames = 60;
            float spacing = 1f / (g - 1), mass = 0.41f / (g * g);
            int At(int i, int j) => j * g + i;
            for (int j = 0; j < g; j++)
                for (int i = 0; i < g; i++)
                    Particles.Add(new Particle { Position = new float3(spacing * i, 0f, spacing * j), Mass = mass });
            const float compliance = 1e-4f, damping = 0.2f;
            for (int j = 0; j < g; j++)
                for (int i = 0; i < g; i++)
                {
                    if (i + 1 < g) Sticks.Add(Rod(At(i, j), At(i + 1, j), spacing, compliance, damping));
                    if (j + 1 < g) Sticks.Add(Rod(At(i, j), At(i, j + 1), spacing, compliance, damping));
                    if (i + 1 < g && j + 1 < g)
                    {
                        Sticks.Add(Rod(At(i, j), At(i + 1, j + 1), spacing * 1.41421356f, compliance, damping));
                        Sticks.Add(Rod(At(i + 1, j), At(i, j + 1), spacing * 1.41421356f, compliance, damping));
                    }
                }
            Pins.Add(new Pin { Particle = At(0, 0), Anchor = Particles[At(0, 0)].Position });
            Pins.Add(new Pin { Particle = At(g - 1, 0), Anchor = Particles[At(g - 1, 0)].Position });
            Init();
        }
    }

    /// <summary>
    /// An n x n x n jelly cube (n = 10, 4 in --quick) of 0.05 m spacing, 0.05 kg particles of radius 0.02 m, structural
    /// and diagonal XPBD sticks of compliance 1e-4 m/N, dropped from 0.3 m onto a plane (friction 0.5); 1 s.
    /// </summary>
    public sealed class JellyScene : ConvergedScene
    {
        public const float JellyDamping = 5f;
        public JellyScene(int n)
        {
            Name = $"jelly {n}x{n}x{n}";
            Kind = "jelly on a plane";
            Frames = 60;
            const float spacing = 0.05f;
            for (int x = 0; x < n; x++)
                for (int y = 0; y < n; y++)
                    for (int z = 0; z < n; z++)
                        Particles.Add(new Particle { Position = new float3(spacing * x, 0.3f + spacing * y, spacing * z), Mass = 0.05f, Radius = 0.02f });
            var grid = new Dictionary<int3, int>();
            for (int i = 0; i < Particles.Count; i++) grid[(int3)math.round(Particles[i].Position / spacing - new float3(0f, 0.3f / spacing, 0f))] = i;
            foreach (var kv in grid)
                for (int dx = -1; dx <= 1; dx++)
                    for (int dy = -1; dy <= 1; dy++)
                        for (int dz = -1; dz <= 1; dz++)
                        {
                            if (!grid.TryGetValue(kv.Key + new int3(dx, dy, dz), out int other) || other <= kv.Value) continue;
                            float d = math.distance(Particles[kv.Value].Position, Particles[other].Position);
                            Sticks.Add(Rod(kv.Value, other, d, 1e-4f, JellyDamping));
                        }
            var plane = ColliderShape.Plane(float3.zero, new float3(0f, 1f, 0f));
            plane.StaticFriction = plane.DynamicFriction = 0.5f;
            Colliders.Add(plane);
            Init();
        }
    }

    /// <summary>
    /// A real JBeam body from the shared corpus (../shared/jbeam-corpus beside the checkout): the ntoff e-kart's main
    /// part as BeamNG assembles it alone, dropped 0.3 m onto a plane (friction 0.5); 1 s. Skipped when the corpus is absent.
    /// </summary>
    public sealed class JBeamScene : ConvergedScene
    {
        public const string File = "ntoff__beamng-mods__kart_main.jbeam";

        public JBeamScene(string corpus, int frames)
        {
            Name = "JBeam e-kart";
            Kind = "vehicle (JBeam)";
            Frames = frames;
            string path = corpus == null ? null : Path.Combine(corpus, File);
            if (path == null || !System.IO.File.Exists(path))
            {
                SkipReason = $"the JBeam corpus is absent (../shared/jbeam-corpus/{File} beside the checkout)";
                ErrorName = "RMS position error / body size";
                Reference = "converged run (not run: " + SkipReason + ")";
                return;
            }
            var body = BodyReader.ReadPath(path);
            if (!body.Succeeded)
            {
                SkipReason = $"{path} did not load: {string.Join("; ", body.Errors)}";
                return;
            }
            Name = "JBeam " + Path.GetFileNameWithoutExtension(File).Replace("ntoff__beamng-mods__", "");
            var c = body.Config;
            float floor = c.Particles.Min(p => p.Position.y) - 0.3f;
            Particles.AddRange(c.Particles);
            Sticks.AddRange(c.Sticks);
            Pins.AddRange(c.Pins);
            Limits.AddRange(c.Limits);
            Colliders.AddRange(c.Colliders.Where(s => s.Type != ColliderType.Mesh));
            var plane = ColliderShape.Plane(new float3(0f, floor, 0f), new float3(0f, 1f, 0f));
            plane.StaticFriction = plane.DynamicFriction = 0.5f;
            Colliders.Add(plane);
            Init();
        }

        /// <summary>The corpus folder found from the working directory or the program's folder upwards, or null.</summary>
        public static string FindCorpus()
        {
            foreach (var start in new[] { Directory.GetCurrentDirectory(), AppContext.BaseDirectory })
                for (var d = new DirectoryInfo(start); d != null; d = d.Parent)
                {
                    var candidate = Path.Combine(d.FullName, "shared", "jbeam-corpus");
                    if (Directory.Exists(candidate)) return candidate;
                }
            return null;
        }
    }
}
