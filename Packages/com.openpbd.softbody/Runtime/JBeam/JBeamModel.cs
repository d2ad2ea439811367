using System.Collections.Generic;
using OpenPbd.IO;

namespace OpenPbd.JBeam
{
    /// <summary>Where a table row came from.</summary>
    public struct JBeamLocation
    {
        public string Source;
        public string Part;
        public int Line;
        public int Column;

        public override string ToString() => $"{Source}({Line},{Column})";
    }

    /// <summary>A node row: its id, BeamNG position (m; +X left, +Y back, +Z up) and options (header cells and modifiers).</summary>
    public sealed class JBeamNode
    {
        public string Id;
        public double X, Y, Z;
        public Dictionary<string, JBeamValue> Options;
        public JBeamLocation Location;
    }

    /// <summary>A beam row: the ids of its nodes and its options.</summary>
    public sealed class JBeamBeam
    {
        public string Id1, Id2;
        public Dictionary<string, JBeamValue> Options;
        public JBeamLocation Location;
    }

    /// <summary>A triangle (quads are split into (1,2,3) and (3,4,1)): kept for collision surfaces and pressure, not simulated.</summary>
    public sealed class JBeamTriangle
    {
        public string Id1, Id2, Id3;
        public Dictionary<string, JBeamValue> Options;
        public JBeamLocation Location;
    }

    /// <summary>A part: its rows, its slots, its variables' defaults, and every other section kept as parsed.</summary>
    public sealed class JBeamPart
    {
        public string Name;
        public string SlotType;
        public string Source;
        public JBeamValue Raw;
        public readonly List<JBeamNode> Nodes = new List<JBeamNode>();
        public readonly List<JBeamBeam> Beams = new List<JBeamBeam>();
        public readonly List<JBeamTriangle> Triangles = new List<JBeamTriangle>();
        /// <summary>Child slot type to default part name, in order.</summary>
        public readonly List<KeyValuePair<string, string>> Slots = new List<KeyValuePair<string, string>>();
        public readonly Dictionary<string, double> Variables = new Dictionary<string, double>();
        /// <summary>Sections not interpreted (refNodes, flexbodies, cameras, ...), as parsed.</summary>
        public readonly Dictionary<string, JBeamValue> OtherSections = new Dictionary<string, JBeamValue>();
        /// <summary>Data rows as written in the file (header and modifier rows excluded).</summary>
        public int NodeRows, BeamRows, TriangleRows, QuadRows;
    }

    /// <summary>The assembled body: chosen parts, then nodes (unique by id) and beams and triangles whose nodes all exist.</summary>
    public sealed class JBeamModel
    {
        public readonly List<JBeamPart> Parts = new List<JBeamPart>();
        public readonly List<JBeamPart> AssembledParts = new List<JBeamPart>();
        public readonly List<JBeamNode> Nodes = new List<JBeamNode>();
        public readonly List<JBeamBeam> Beams = new List<JBeamBeam>();
        public readonly List<JBeamTriangle> Triangles = new List<JBeamTriangle>();
        /// <summary>Every assembled part's variables with their defaults (vehicle-wide, as in BeamNG).</summary>
        public readonly Dictionary<string, double> Variables = new Dictionary<string, double>();
    }

    /// <summary>What loading JBeam produced: the model (always, possibly partial), the warnings and the errors.</summary>
    public sealed class JBeamLoadResult
    {
        public JBeamModel Model;
        public readonly List<ConfigMessage> Warnings = new List<ConfigMessage>();
        public readonly List<ConfigMessage> Errors = new List<ConfigMessage>();
    }
}
