using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;
using System.Text.Json;
using OpenPbd.Diagnostics;
using OpenPbd.Solver;

namespace OpenPbd.Cli
{
    /// <summary>
    /// The --report file: {"file", "settings" (the solver's, the run's frames and every, and the JBeam assembly options
    /// part, config and slot when given), "frames": [{"frame", "time", "velocityTime", "kinetic", "gravitational",
    /// "elastic", "maxStrain", "particles": [{"id", "position", "velocity"}]}]}, written as the run goes. "position" is at
    /// "time"; "velocity" is the Verlet velocity (x - x_prev) / h, the mean over the last substep h, which is the velocity
    /// at "velocityTime" = time - h / 2 (frame 0: the configured velocity, at time 0). Values JSON cannot hold are null.
    /// </summary>
    sealed class ReportWriter : IDisposable
    {
        readonly FileStream m_Stream;
        readonly Utf8JsonWriter m_Json;

        public ReportWriter(string path, string file, SolverSettings s, int frames, int every, Options assembly)
        {
            m_Stream = File.Create(path);
            m_Json = new Utf8JsonWriter(m_Stream, new JsonWriterOptions { Indented = false });
            m_Json.WriteStartObject();
            m_Json.WriteString("file", file);
            m_Json.WriteStartObject("settings");
            m_Json.WriteNumber("dt", s.Dt);
            m_Json.WriteNumber("substeps", s.Substeps);
            m_Json.WriteNumber("iterations", s.Iterations);
            Vector("gravity", s.Gravity.x, s.Gravity.y, s.Gravity.z);
            m_Json.WriteNumber("drag", s.Drag);
            m_Json.WriteNumber("maxSpeed", s.MaxSpeed);
            m_Json.WriteString("mode", s.Mode == SolverMode.Colored ? "colored" : "sequential");
            m_Json.WriteNumber("frames", frames);
            m_Json.WriteNumber("every", every);
            AssemblyArguments.Write(m_Json, assembly);
            m_Json.WriteEndObject();
            m_Json.WriteStartArray("frames");
        }

        public void Frame(SoftbodySimulation sim, IReadOnlyList<string> ids, EnergyReport e)
        {
            m_Json.WriteStartObject();
            m_Json.WriteNumber("frame", sim.Frame);
            m_Json.WriteNumber("time", sim.Time);
            m_Json.WriteNumber("velocityTime", sim.Time - 0.5 * sim.PreviousSubstep);
            Number("kinetic", e.Kinetic);
            Number("gravitational", e.Gravitational);
            Number("elastic", e.Elastic);
            Number("maxStrain", e.MaxStrain);
            m_Json.WriteStartArray("particles");
            for (int i = 0; i < sim.System.ParticleCount; i++)
            {
                // World coordinates, whatever the body's local frame: its origin plus the shortest decimal of the float offset.
                var o = sim.System.Origin;
                var x = sim.System.Positions[i];
                var v = sim.Velocity(i);
                m_Json.WriteStartObject();
                m_Json.WriteString("id", ids[i]);
                Vector("position", o.x + Shortest(x.x), o.y + Shortest(x.y), o.z + Shortest(x.z));
                Vector("velocity", v.x, v.y, v.z);
                m_Json.WriteEndObject();
            }
            m_Json.WriteEndArray();
            m_Json.WriteEndObject();
            m_Json.Flush();
        }

        /// <summary>A JSON number, or null for a value JSON cannot hold (NaN, an infinity), so a report is always complete and valid.</summary>
        void Number(double v)
        {
            if (double.IsNaN(v) || double.IsInfinity(v)) m_Json.WriteNullValue();
            else m_Json.WriteNumberValue(v);
        }

        void Number(string name, double v)
        {
            m_Json.WritePropertyName(name);
            Number(v);
        }

        static double Shortest(float f) => double.Parse(f.ToString("R", CultureInfo.InvariantCulture), CultureInfo.InvariantCulture);

        void Vector(string name, float x, float y, float z) => Vector(name, Shortest(x), Shortest(y), Shortest(z));

        void Vector(string name, double x, double y, double z)
        {
            m_Json.WriteStartArray(name);
            Number(x);
            Number(y);
            Number(z);
            m_Json.WriteEndArray();
        }

        public void Dispose()
        {
            m_Json.WriteEndArray();
            m_Json.WriteEndObject();
            m_Json.Dispose();
            m_Stream.Dispose();
        }
    }
}
