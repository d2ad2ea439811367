using System;
using System.Collections.Generic;
using System.Globalization;
using System.Text;
using Newtonsoft.Json;
using OpenPbd.Collision;
using OpenPbd.Dynamics;
using OpenPbd.Solver;
using Unity.Mathematics;

namespace OpenPbd.IO
{
    /// <summary>
    /// Writes a <see cref="ParticleConfig"/> as the JSON particle configuration (format "openpbd-softbody", version 1), the
    /// inverse of <see cref="ParticleConfigReader"/>: reading the text back gives the same particles (positions, velocities,
    /// masses, radii), sticks (ends, rest length, model with its compliance or stiffness, damping, kind), pins, colliders
    /// and solver settings. Floats are written with the shortest text that reads back to the same float.
    /// <para>
    /// Version 1 cannot say everything a graph can hold; <see cref="Unwritable"/> lists what a graph has that the format
    /// cannot express, and <see cref="Write"/> refuses such a graph (ArgumentException) rather than write a different one:
    /// plastic or breaking limits (JBeam's beamDeform / beamStrength), damper sticks and broken sticks, a pin whose anchor
    /// is not its particle's position (the format's "fixed" pins a particle where it is), a particle pinned twice, height
    /// field colliders, and non-finite numbers. A stick keeps only its model's material: an XPBD stick's stiffness and a PBD
    /// stick's compliance read back as the format's defaults (1 and 0).
    /// </para>
    /// </summary>
    public static class ParticleConfigWriter
    {
        /// <summary>The JSON text of <paramref name="config"/>. Throws ArgumentException when <see cref="Unwritable"/> is not empty.</summary>
        public static string Write(ParticleConfig config)
        {
            if (config == null) throw new ArgumentNullException(nameof(config));
            var problems = Unwritable(config);
            if (problems.Count > 0)
                throw new ArgumentException("the particle configuration format cannot express this graph: " + string.Join("; ", problems), nameof(config));

            var ids = IdsOf(config);
            var fixedParticles = new HashSet<int>();
            foreach (var pin in config.Pins) fixedParticles.Add(pin.Particle);
            var sb = new StringBuilder(256 + 96 * config.Particles.Count + 112 * config.Sticks.Count);
            sb.Append("{\n  \"format\": ").Append(Str(ParticleConfigReader.Format)).Append(",\n  \"version\": ").Append(ParticleConfigReader.Version).Append(",\n");
            WriteSolver(sb, config.Solver, config.Collision);

            sb.Append("  \"particles\": [");
            for (int i = 0; i < config.Particles.Count; i++)
            {
                var p = config.Particles[i];
                sb.Append(i == 0 ? "\n" : ",\n").Append("    { \"id\": ").Append(Str(ids[i])).Append(", \"position\": ").Append(Vec(p.Position)).Append(", \"mass\": ").Append(Num(p.Mass));
                if (!p.Velocity.Equals(float3.zero)) sb.Append(", \"velocity\": ").Append(Vec(p.Velocity));
                if (p.Radius != 0f) sb.Append(", \"radius\": ").Append(Num(p.Radius));
                if (fixedParticles.Contains(i)) sb.Append(", \"fixed\": true");
                sb.Append(" }");
            }
            sb.Append("\n  ]");

            if (config.Sticks.Count > 0)
            {
                sb.Append(",\n  \"sticks\": [");
                for (int i = 0; i < config.Sticks.Count; i++)
                {
                    var s = config.Sticks[i];
                    sb.Append(i == 0 ? "\n" : ",\n").Append("    { \"a\": ").Append(Str(ids[s.A])).Append(", \"b\": ").Append(Str(ids[s.B]))
                      .Append(", \"restLength\": ").Append(Num(s.RestLength));
                    if (s.Model == StickModel.Xpbd) sb.Append(", \"compliance\": ").Append(Num(s.Compliance));
                    else sb.Append(", \"stiffness\": ").Append(Num(s.Stiffness));
                    if (s.Damping != 0f) sb.Append(", \"damping\": ").Append(Num(s.Damping));
                    if (s.Kind != StickKind.Bilateral) sb.Append(", \"kind\": ").Append(Str(KindName(s.Kind)));
                    sb.Append(" }");
                }
                sb.Append("\n  ]");
            }

            if (config.Colliders.Count > 0)
            {
                sb.Append(",\n  \"colliders\": [");
                for (int i = 0; i < config.Colliders.Count; i++)
                {
                    sb.Append(i == 0 ? "\n    " : ",\n    ");
                    WriteCollider(sb, config.Colliders[i], config.Meshes);
                }
                sb.Append("\n  ]");
            }
            sb.Append("\n}\n");
            return sb.ToString();
        }

        /// <summary>What <paramref name="config"/> holds that the format cannot express (empty when it can be written).</summary>
        public static List<string> Unwritable(ParticleConfig config)
        {
            var problems = new List<string>();
            for (int i = 0; i < config.Limits.Count; i++)
            {
                var l = config.Limits[i];
                if (!float.IsPositiveInfinity(l.DeformForce) || !float.IsPositiveInfinity(l.BreakForce))
                {
                    problems.Add($"stick {i} has a plastic or breaking limit");
                    break;
                }
            }
            for (int i = 0; i < config.Sticks.Count; i++)
            {
                var s = config.Sticks[i];
                if (s.Model == StickModel.Damper) { problems.Add($"stick {i} is a damper"); break; }
                if (s.Kind == StickKind.Broken) { problems.Add($"stick {i} is broken"); break; }
                if (!Finite(s.RestLength) || !Finite(s.Compliance) || !Finite(s.Stiffness) || !Finite(s.Damping)) { problems.Add($"stick {i} has a non-finite value"); break; }
            }
            for (int i = 0; i < config.Particles.Count; i++)
            {
                var p = config.Particles[i];
                if (!math.all(math.isfinite(p.Position)) || !math.all(math.isfinite(p.Velocity)) || !Finite(p.Mass) || !Finite(p.Radius))
                {
                    problems.Add($"particle {i} has a non-finite value");
                    break;
                }
            }
            var pinned = new HashSet<int>();
            foreach (var pin in config.Pins)
            {
                if (!pinned.Add(pin.Particle)) { problems.Add($"particle {pin.Particle} is pinned twice"); break; }
                if (pin.Particle < 0 || pin.Particle >= config.Particles.Count) { problems.Add($"a pin names particle {pin.Particle}, outside the graph"); break; }
                if (!pin.Anchor.Equals(config.Particles[pin.Particle].Position)) { problems.Add($"particle {pin.Particle} is pinned away from its position"); break; }
            }
            foreach (var c in config.Colliders)
                if (c.Type == ColliderType.HeightField) { problems.Add("a height field collider"); break; }
            return problems;
        }

        /// <summary>The graph's particle ids when they name every particle once, otherwise "p0", "p1", ...</summary>
        static IReadOnlyList<string> IdsOf(ParticleConfig config)
        {
            if (config.ParticleIds.Count == config.Particles.Count && config.ParticleIds.IsNumbered) return config.ParticleIds; // distinct, none empty
            if (config.ParticleIds.Count == config.Particles.Count)
            {
                var seen = new HashSet<string>();
                bool usable = true;
                foreach (var id in config.ParticleIds)
                    if (string.IsNullOrEmpty(id) || !seen.Add(id)) { usable = false; break; }
                if (usable) return config.ParticleIds;
            }
            var ids = new List<string>(config.Particles.Count);
            for (int i = 0; i < config.Particles.Count; i++) ids.Add("p" + i.ToString(CultureInfo.InvariantCulture));
            return ids;
        }

        static void WriteSolver(StringBuilder sb, SolverSettings s, CollisionSettings c)
        {
            sb.Append("  \"solver\": { \"dt\": ").Append(Num(s.Dt)).Append(", \"substeps\": ").Append(s.Substeps.ToString(CultureInfo.InvariantCulture))
              .Append(", \"iterations\": ").Append(s.Iterations.ToString(CultureInfo.InvariantCulture)).Append(", \"gravity\": ").Append(Vec(s.Gravity))
              .Append(", \"drag\": ").Append(Num(s.Drag)).Append(", \"maxSpeed\": ").Append(Num(s.MaxSpeed))
              .Append(", \"maxSubstepDt\": ").Append(Num(s.MaxSubstepDt)).Append(", \"maxFrameDt\": ").Append(Num(s.MaxFrameDt))
              .Append(", \"correctPbdStiffness\": ").Append(s.CorrectPbdStiffness ? "true" : "false")
              .Append(", \"mode\": ").Append(Str(s.Mode == SolverMode.Colored ? "colored" : "sequential"))
              .Append(", \"radius\": ").Append(Num(c.DefaultRadius)).Append(", \"maxDepenetrationSpeed\": ").Append(Num(c.MaxDepenetrationSpeed))
              .Append(" },\n");
        }

        static void WriteCollider(StringBuilder sb, ColliderShape c, List<CollisionMesh> meshes)
        {
            float3 up = math.mul(c.Rotation, new float3(0f, 1f, 0f));
            switch (c.Type)
            {
                case ColliderType.Plane:
                    sb.Append("{ \"type\": \"plane\", \"point\": ").Append(Vec(c.Position)).Append(", \"normal\": ").Append(Vec(up));
                    break;
                case ColliderType.Sphere:
                    sb.Append("{ \"type\": \"sphere\", \"center\": ").Append(Vec(c.Position)).Append(", \"radius\": ").Append(Num(c.Radius));
                    break;
                case ColliderType.Box:
                    sb.Append("{ \"type\": \"box\", \"center\": ").Append(Vec(c.Position)).Append(", \"halfExtents\": ").Append(Vec(c.HalfExtents))
                      .Append(", \"rotation\": ").Append(Quat(c.Rotation));
                    break;
                case ColliderType.Capsule:
                    sb.Append("{ \"type\": \"capsule\", \"a\": ").Append(Vec(c.Position - up * c.HalfHeight)).Append(", \"b\": ").Append(Vec(c.Position + up * c.HalfHeight))
                      .Append(", \"radius\": ").Append(Num(c.Radius));
                    break;
                case ColliderType.Mesh:
                {
                    var mesh = meshes[c.MeshIndex];
                    sb.Append("{ \"type\": \"mesh\", \"center\": ").Append(Vec(c.Position)).Append(", \"rotation\": ").Append(Quat(c.Rotation)).Append(", \"vertices\": [");
                    for (int v = 0; v < mesh.Vertices.Length; v++) sb.Append(v == 0 ? "" : ", ").Append(Vec(mesh.Vertices[v]));
                    sb.Append("], \"triangles\": [");
                    for (int t = 0; t < mesh.Triangles.Length; t++)
                    {
                        var tri = mesh.Triangles[t];
                        sb.Append(t == 0 ? "[" : ", [").Append(tri.x.ToString(CultureInfo.InvariantCulture)).Append(", ")
                          .Append(tri.y.ToString(CultureInfo.InvariantCulture)).Append(", ").Append(tri.z.ToString(CultureInfo.InvariantCulture)).Append(']');
                    }
                    sb.Append(']');
                    break;
                }
                default:
                    throw new ArgumentException($"collider type {c.Type} cannot be written");
            }
            sb.Append(", \"staticFriction\": ").Append(Num(c.StaticFriction)).Append(", \"dynamicFriction\": ").Append(Num(c.DynamicFriction))
              .Append(", \"restitution\": ").Append(Num(c.Restitution));
            if (!c.Velocity.Equals(float3.zero)) sb.Append(", \"velocity\": ").Append(Vec(c.Velocity));
            if (!c.AngularVelocity.Equals(float3.zero)) sb.Append(", \"angularVelocity\": ").Append(Vec(c.AngularVelocity));
            sb.Append(" }");
        }

        static string KindName(StickKind kind) => kind == StickKind.CompressionOnly ? "compressionOnly" : kind == StickKind.TensionOnly ? "tensionOnly" : "bilateral";

        static bool Finite(float v) => !float.IsNaN(v) && !float.IsInfinity(v);

        /// <summary>The shortest text that reads back to the same float ("R"), always with a decimal point or exponent.</summary>
        static string Num(float v)
        {
            string s = v.ToString("R", CultureInfo.InvariantCulture);
            return s.IndexOfAny(new[] { '.', 'E', 'e' }) < 0 ? s + ".0" : s;
        }

        static string Vec(float3 v) => "[" + Num(v.x) + ", " + Num(v.y) + ", " + Num(v.z) + "]";
        static string Quat(quaternion q) => "[" + Num(q.value.x) + ", " + Num(q.value.y) + ", " + Num(q.value.z) + ", " + Num(q.value.w) + "]";
        static string Str(string s) => JsonConvert.ToString(s);
    }
}
