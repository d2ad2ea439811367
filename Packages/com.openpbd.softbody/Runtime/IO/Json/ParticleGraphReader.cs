using System;
using System.Collections.Generic;
using System.Globalization;
using Newtonsoft.Json;
using OpenPbd.Dynamics;
using Unity.Mathematics;

namespace OpenPbd.IO.Json
{
    /// <summary>What the "defaults" object gives particles and sticks that do not say.</summary>
    struct ConfigDefaults
    {
        public float Mass, Compliance, Damping, Stiffness;
        public bool HasCompliance, HasStiffness;
        public StickKind Kind;

        public static ConfigDefaults None => new ConfigDefaults { Mass = 1f, Stiffness = 1f, Kind = StickKind.Bilateral };
    }

    /// <summary>
    /// Streams the "particles" and "sticks" arrays into a <see cref="ParticleConfig"/>, one reused buffer per element and
    /// no token tree. The arrays may come in either order: sticks read before the particles keep their ids and locations
    /// until the particles are known. What the "defaults" give is filled in at <see cref="Finish"/>, so "defaults" may
    /// come last too.
    /// <para>
    /// A particle with any error is rejected (it keeps its slot, so indices are the file's, but the read fails). A stick
    /// naming a rejected particle is skipped with a warning that says so and points at the particle, instead of a second,
    /// wrong error; when "particles" itself is missing or not an array, stick ids are not checked at all.
    /// </para>
    /// </summary>
    sealed class ParticleGraphReader
    {
        static readonly string[] ParticleKeys = { "id", "position", "mass", "fixed", "velocity", "radius" };
        static readonly string[] StickKeys = { "a", "b", "compliance", "stiffness", "damping", "restLength", "kind" };

        /// <summary>The <see cref="JsonObjectBuffer.Given"/> of a stick that gives only its ends, the usual one: nothing else to read.</summary>
        const ulong EndsOnly = 0b11;

        /// <summary>The property names of particles and sticks.</summary>
        public static readonly string[] Keys = { "id", "position", "mass", "fixed", "velocity", "radius", "a", "b", "compliance", "stiffness", "damping", "restLength", "kind" };

        /// <summary>In a stick read before its defaults: "not given" (NaN for the floats).</summary>
        const StickKind NoKind = (StickKind)255;

        /// <summary>A stick read before the particles: its ends by id, with where they are.</summary>
        struct PendingStick
        {
            public Stick Stick;
            public bool HasRestLength;
            public string A, B;
            public int Index, Line, Column, LineA, ColumnA, LineB, ColumnB;
        }

        readonly ParticleConfig m_Config;
        readonly ConfigMessages m_Messages;
        readonly JsonObjectBuffer m_Particle, m_Stick;
        readonly ParticleIdIndex m_Ids;
        readonly HashSet<int> m_Rejected = new HashSet<int>();
        List<PendingStick> m_Pending;
        bool m_ParticlesRead, m_ParticlesUnusable;

        public ParticleGraphReader(ParticleConfig config, ConfigMessages messages)
        {
            m_Config = config;
            m_Messages = messages;
            m_Ids = new ParticleIdIndex(config.ParticleIds);
            m_Particle = new JsonObjectBuffer(ParticleKeys, messages);
            m_Stick = new JsonObjectBuffer(StickKeys, messages);
        }

        /// <summary>Reads the particles array (the cursor on its StartArray, left on its EndArray).</summary>
        public void ReadParticles(JsonCursor cursor, int line, int column)
        {
            int index = m_Particle.ReadEach(cursor, "particles", "particle", (p, _) => ReadParticle(p), () => { m_Ids.Add(null, m_Config.Particles.Count); Reject(null); });
            if (index == 0)
            {
                // One error: the sticks cannot name anything, and are not each reported as naming an unknown id.
                m_Messages.Error("particles", line, column, "particles is empty");
                m_ParticlesUnusable = true;
            }
            m_ParticlesRead = true;
            ResolvePending();
        }

        void ReadParticle(JsonObjectBuffer p)
        {
            int errors = m_Messages.ErrorCount;
            var id = p.Id("id");
            var position = p.Vector("position", true, SimulationLimits.MaxCoordinate);
            var mass = p.Float("mass");
            var radius = p.Float("radius") ?? 0f;
            if (!(radius >= 0f)) p.Error("radius", $"radius must be >= 0, got {radius}");
            var velocity = p.Vector("velocity", false, SimulationLimits.MaxSpeed) ?? float3.zero;
            bool isFixed = p.Bool("fixed") ?? false;
            if (mass.HasValue && SimulationLimits.MassError(mass.Value) is string massError) p.Error("mass", massError);
            int first = m_Ids.Add(id, m_Config.Particles.Count);
            if (first >= 0) p.Error("id", $"duplicate particle id \"{JsonCursor.Cut(id)}\" (first at particles[{first}])");
            if (m_Messages.ErrorCount != errors || !position.HasValue) { Reject(id); return; }
            if (isFixed) m_Config.Pins.Add(new Pin { Particle = m_Config.Particles.Count, Anchor = position.Value });
            m_Config.ParticleIds.Add(id);
            // Mass NaN: the defaults' mass, filled in by Finish.
            m_Config.Particles.Add(new Particle { Position = position.Value, Velocity = velocity, Mass = mass ?? float.NaN, Radius = radius });
        }

        /// <summary>A rejected element keeps its slot, so that particle indices stay the file's.</summary>
        void Reject(string id)
        {
            m_Rejected.Add(m_Config.Particles.Count);
            m_Config.ParticleIds.Add(id ?? "");
            m_Config.Particles.Add(default);
        }

        /// <summary>Reads the sticks array (the cursor on its StartArray, left on its EndArray).</summary>
        public void ReadSticks(JsonCursor cursor) => m_Stick.ReadEach(cursor, "sticks", "stick", ReadStick);

        /// <summary>The keys of a stick's ends in <see cref="StickKeys"/>.</summary>
        const int StickA = 0, StickB = 1;

        void ReadStick(JsonObjectBuffer s, int index)
        {
            if (s.Given == EndsOnly && TryAddEndsOnly(s)) return;
            int errors = m_Messages.ErrorCount;
            string a = s.Id("a"), b = s.Id("b");
            float? compliance = null, stiffness = null, damping = null, rest = null;
            StickKind? kind = null;
            if (s.Given != EndsOnly)
            {
                compliance = s.Float("compliance");
                stiffness = s.Float("stiffness");
                damping = s.Float("damping");
                rest = s.Float("restLength");
                kind = ConfigSections.ReadKind(s);
            }
            if (compliance.HasValue && stiffness.HasValue) s.Warning("stiffness", "both compliance and stiffness: compliance (XPBD) wins, stiffness is ignored");
            if (rest.HasValue && !(rest.Value >= 0f)) s.Error("restLength", $"restLength must be >= 0, got {rest.Value}");
            else if (rest.HasValue && rest.Value > SimulationLimits.MaxRestLength)
                s.Error("restLength", FormattableString.Invariant($"restLength must be at most {SimulationLimits.MaxRestLength:G3} m (SimulationLimits: the farthest two positions can be apart), got {rest.Value:G9}"));
            if (compliance.HasValue && !(compliance.Value >= 0f)) s.Error("compliance", $"compliance must be >= 0, got {compliance.Value}");
            if (damping.HasValue && !(damping.Value >= 0f)) s.Error("damping", $"damping must be >= 0, got {damping.Value}");
            if (stiffness.HasValue && !(stiffness.Value >= 0f && stiffness.Value <= 1f)) s.Error("stiffness", $"stiffness must be in [0, 1], got {stiffness.Value}");
            if (a == null || b == null || m_Messages.ErrorCount != errors || m_ParticlesUnusable) return;

            var stick = new Stick
            {
                RestLength = rest ?? float.NaN,
                Compliance = compliance ?? float.NaN,
                Stiffness = stiffness ?? float.NaN,
                Damping = damping ?? float.NaN,
                Kind = kind ?? NoKind,
            };
            ref readonly var atA = ref s["a"];
            ref readonly var atB = ref s["b"];
            var pending = new PendingStick
            {
                Stick = stick, HasRestLength = rest.HasValue, A = a, B = b, Index = index, Line = s.Line, Column = s.Column,
                LineA = atA.Line, ColumnA = atA.Column, LineB = atB.Line, ColumnB = atB.Column,
            };
            if (m_ParticlesRead) Add(pending);
            else (m_Pending ??= new List<PendingStick>()).Add(pending);
        }

        /// <summary>
        /// The usual stick: only its ends, both ids of particles read before it and accepted, apart. It is added as
        /// <see cref="Add"/> would add it, without the general path's bookkeeping (a test holds the two equal); any other
        /// stick, and any stick the general path would report, returns false and goes that way.
        /// </summary>
        bool TryAddEndsOnly(JsonObjectBuffer s)
        {
            if (!m_ParticlesRead || m_ParticlesUnusable || m_Rejected.Count != 0) return false;
            ref readonly var atA = ref s.ValueAt(StickA);
            ref readonly var atB = ref s.ValueAt(StickB);
            if (atA.Token != JsonToken.String || atB.Token != JsonToken.String) return false;
            if (!m_Ids.TryGetIndex(atA.Text, out int a) || !m_Ids.TryGetIndex(atB.Text, out int b) || a == b) return false;
            float rest = math.distance(m_Config.Particles[a].Position, m_Config.Particles[b].Position);
            if (rest == 0f) return false;
            m_Config.Sticks.Add(new Stick
            {
                A = a, B = b, RestLength = rest, Compliance = float.NaN, Stiffness = float.NaN, Damping = float.NaN, Kind = NoKind,
            });
            return true;
        }

        void ResolvePending()
        {
            if (m_Pending == null) return;
            if (m_ParticlesUnusable) { m_Pending = null; return; } // said once, at "particles"
            foreach (var p in m_Pending) Add(p);
            m_Pending = null;
        }

        void Add(in PendingStick p)
        {
            int a = Resolve(p, "a", p.A, p.LineA, p.ColumnA), b = Resolve(p, "b", p.B, p.LineB, p.ColumnB);
            if (a < 0 || b < 0) return;
            if (a == b)
            {
                m_Messages.Error(StickPath(p, "b"), p.LineB, p.ColumnB, $"stick joins particle \"{p.A}\" to itself");
                return;
            }
            var stick = p.Stick;
            stick.A = a;
            stick.B = b;
            if (!p.HasRestLength) stick.RestLength = math.distance(m_Config.Particles[a].Position, m_Config.Particles[b].Position);
            if (stick.RestLength == 0f)
                m_Messages.Warning(StickPath(p, null), p.Line, p.Column, "zero-length stick: it acts only once its particles separate, with no direction while they coincide");
            m_Config.Sticks.Add(stick);
        }

        int Resolve(in PendingStick p, string end, string id, int line, int column)
        {
            if (!m_Ids.TryGetIndex(id, out int index))
            {
                m_Messages.Error(StickPath(p, end), line, column, $"unknown particle id \"{JsonCursor.Cut(id)}\"");
                return -1;
            }
            if (m_Rejected.Count != 0 && m_Rejected.Contains(index))
            {
                m_Messages.Warning(StickPath(p, end), line, column, $"particle \"{JsonCursor.Cut(id)}\" was rejected (see particles[{index}]); the stick is skipped");
                return -1;
            }
            return index;
        }

        static string StickPath(in PendingStick p, string end) =>
            "sticks[" + p.Index.ToString(CultureInfo.InvariantCulture) + "]" + (end == null ? "" : "." + end);

        /// <summary>
        /// After the whole document: resolves sticks still waiting for particles (none are checked when "particles" was
        /// missing or not an array: that error is the only one), and fills in what the defaults give.
        /// </summary>
        public void Finish(ConfigDefaults defaults, bool particlesUsable)
        {
            if (!particlesUsable) m_Pending = null;
            ResolvePending();
            var particles = m_Config.Particles;
            for (int i = 0; i < particles.Count; i++)
            {
                if (!float.IsNaN(particles[i].Mass)) continue;
                var p = particles[i];
                p.Mass = defaults.Mass;
                particles[i] = p;
            }
            var sticks = m_Config.Sticks;
            for (int i = 0; i < sticks.Count; i++)
            {
                var s = sticks[i];
                bool ownCompliance = !float.IsNaN(s.Compliance), ownStiffness = !float.IsNaN(s.Stiffness);
                bool xpbd = ownCompliance || ownStiffness ? ownCompliance : defaults.HasCompliance || !defaults.HasStiffness;
                s.Model = xpbd ? StickModel.Xpbd : StickModel.Pbd;
                if (!ownCompliance) s.Compliance = defaults.Compliance;
                if (!ownStiffness) s.Stiffness = defaults.Stiffness;
                if (float.IsNaN(s.Damping)) s.Damping = defaults.Damping;
                if (s.Kind == NoKind) s.Kind = defaults.Kind;
                sticks[i] = s;
            }
        }

        /// <summary>Sticks read while the particles were not yet known, for when "particles" never comes.</summary>
        public void ParticlesUnusable() => m_ParticlesUnusable = true;
    }
}
