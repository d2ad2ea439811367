using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;
using System.Linq;
using OpenPbd.Collision;
using OpenPbd.Diagnostics;
using OpenPbd.Dynamics;
using OpenPbd.IO;
using Unity.Mathematics;

namespace OpenPbd.Cli
{
    /// <summary>
    /// simulate --png FILE: a filmstrip of chosen frames (--png-frames a,b,c; default five frames evenly over the run),
    /// side by side, like the thesis' figures 11 to 16, seen by an orthographic camera (--camera yaw,pitch in degrees;
    /// 0,0 looks along +z with +x right and +y up, as Unity's default camera; positive pitch looks down). Each panel shows
    /// the colliders (planes as the ground they bound, spheres, boxes and capsules in outline), the JBeam triangles as a
    /// translucent surface when the body has them (what a skin would cover), the sticks coloured by strain with the
    /// gizmos' scale (<see cref="StrainColors"/>, binned as the gizmo drawer bins them; broken sticks not drawn), the
    /// particles as crosses (dots beyond 400 particles) and the pins as yellow squares, under a "t = ... s" label. Every
    /// panel has the same scale, fitted to all the chosen frames.
    /// </summary>
    sealed class FilmstripWriter
    {
        public const int PanelSize = 240, Gap = 4, LabelHeight = 22;
        public static readonly float4 Ground = new float4(0.12f, 0.12f, 0.12f, 1f), ColliderLine = new float4(0.35f, 0.75f, 0.35f, 1f),
            Surface = new float4(0.75f, 0.75f, 0.8f, 0.3f), Label = new float4(0.85f, 0.85f, 0.85f, 1f);
        const float Margin = 0.1f;

        struct Snapshot
        {
            public int Frame;
            public double Time;
            public float3[] Positions;
            public StickKind[] Kinds;
        }

        readonly string m_Path;
        readonly HashSet<int> m_Frames;
        readonly float3 m_Right, m_Up, m_Forward;
        readonly IReadOnlyList<ColliderShape> m_Colliders;
        readonly List<int3> m_Triangles;
        readonly List<Snapshot> m_Snapshots = new List<Snapshot>();
        int2[] m_Sticks;
        float[] m_Rest;
        int[] m_Pins;
        float2 m_Min, m_Scale2;
        float m_Scale;

        public FilmstripWriter(string path, IEnumerable<int> frames, float yawDegrees, float pitchDegrees, IReadOnlyList<ColliderShape> colliders, IEnumerable<int3> triangles)
        {
            m_Path = path;
            m_Frames = new HashSet<int>(frames);
            float yaw = math.radians(yawDegrees), pitch = math.radians(pitchDegrees);
            m_Forward = new float3(math.sin(yaw) * math.cos(pitch), -math.sin(pitch), math.cos(yaw) * math.cos(pitch));
            m_Right = new float3(math.cos(yaw), 0f, -math.sin(yaw));
            m_Up = math.cross(m_Forward, m_Right);
            m_Colliders = colliders ?? Array.Empty<ColliderShape>();
            m_Triangles = triangles?.ToList() ?? new List<int3>();
        }

        /// <summary>The writer for simulate's options, or null without --png; <paramref name="frames"/> is the run's length.</summary>
        public static FilmstripWriter FromOptions(Options o, int frames, BodyReadResult body)
        {
            if (!(o.String("png") is string path)) return null;
            var chosen = o.String("png-frames") is string list
                ? list.Split(',').Select(s => int.TryParse(s.Trim(), NumberStyles.Integer, CultureInfo.InvariantCulture, out int f) && f >= 0 && f <= frames
                    ? f : throw new UsageException($"--png-frames takes frame numbers from 0 to {frames}, comma-separated, got '{s}'")).ToArray()
                : Enumerable.Range(0, 5).Select(k => (int)Math.Round(k * frames / 4.0)).ToArray();
            return Create(o, "png", path, chosen, body);
        }

        /// <summary>
        /// The writer of simulate's --gif (null without it): frames 0, k, 2k, ... up to the run's <paramref name="frames"/>,
        /// k from --gif-every (default: about 50 pictures).
        /// </summary>
        public static FilmstripWriter GifFromOptions(Options o, int frames, BodyReadResult body)
        {
            if (!(o.String("gif") is string path)) return null;
            int every = o.Int("gif-every", 1, 1_000_000) ?? Math.Max(1, frames / 50);
            var writer = Create(o, "gif", path, Enumerable.Range(0, frames / every + 1).Select(k => k * every), body);
            writer.Interval = every;
            return writer;
        }

        /// <summary>Frames between two pictures of a --gif writer (1 for a filmstrip).</summary>
        public int Interval { get; private set; } = 1;

        static FilmstripWriter Create(Options o, string option, string path, IEnumerable<int> chosen, BodyReadResult body)
        {
            if (Directory.Exists(path)) throw new UsageException($"--{option} {path} is a folder: give a file path");
            string folder = Path.GetDirectoryName(Path.GetFullPath(path));
            if (!Directory.Exists(folder)) throw new UsageException($"--{option} {path}: the folder {folder} does not exist");
            float yaw = 0f, pitch = 0f;
            if (o.String("camera") is string camera)
            {
                var parts = camera.Split(',');
                if (parts.Length != 2 || !float.TryParse(parts[0], NumberStyles.Float, CultureInfo.InvariantCulture, out yaw) ||
                    !float.TryParse(parts[1], NumberStyles.Float, CultureInfo.InvariantCulture, out pitch) || !math.isfinite(yaw) || !math.isfinite(pitch))
                    throw new UsageException($"--camera takes yaw,pitch in degrees, got '{camera}'");
            }
            return new FilmstripWriter(path, chosen, yaw, pitch, body.Config.Colliders, Triangles(body));
        }

        /// <summary>The JBeam body's triangles as particle indices (none for a JSON body).</summary>
        static IEnumerable<int3> Triangles(BodyReadResult body)
        {
            if (body.JBeamModel == null) yield break;
            var index = new Dictionary<string, int>();
            for (int i = 0; i < body.Config.ParticleIds.Count; i++) index[body.Config.ParticleIds[i]] = i;
            foreach (var t in body.JBeamModel.Triangles)
                if (index.TryGetValue(t.Id1, out int a) && index.TryGetValue(t.Id2, out int b) && index.TryGetValue(t.Id3, out int c))
                    yield return new int3(a, b, c);
        }

        public bool Wants(int frame) => m_Frames.Contains(frame);

        /// <summary>Records the state at <paramref name="frame"/> if it is one of the chosen frames (world positions).</summary>
        public void Capture(int frame, double time, VerletParticleSystem system)
        {
            if (!Wants(frame)) return;
            if (m_Sticks == null)
            {
                m_Sticks = new int2[system.StickCount];
                m_Rest = new float[system.StickCount];
                for (int s = 0; s < system.StickCount; s++)
                {
                    m_Sticks[s] = new int2(system.Sticks[s].A, system.Sticks[s].B);
                    m_Rest[s] = system.Sticks[s].RestLength;
                }
            }
            var positions = new float3[system.ParticleCount];
            for (int i = 0; i < positions.Length; i++) positions[i] = (float3)system.WorldPosition(i);
            var kinds = new StickKind[system.StickCount];
            for (int s = 0; s < kinds.Length; s++) kinds[s] = system.Sticks[s].Kind;
            m_Pins = new int[system.Pins.Length];
            for (int p = 0; p < m_Pins.Length; p++) m_Pins[p] = system.Pins[p].Particle;
            m_Snapshots.Add(new Snapshot { Frame = frame, Time = time, Positions = positions, Kinds = kinds });
        }

        public int PanelCount => m_Snapshots.Count;

        float2 Project(float3 p) => new float2(math.dot(p, m_Right), math.dot(p, m_Up));

        /// <summary>The pixel of world point <paramref name="p"/> in panel <paramref name="panel"/> (after <see cref="Render"/>).</summary>
        public float2 ToPixel(int panel, float3 p)
        {
            float2 s = (Project(p) - m_Min) * m_Scale;
            return new float2(panel * (PanelSize + Gap) + m_Scale2.x + s.x, LabelHeight + PanelSize - m_Scale2.y - s.y);
        }

        /// <summary>Draws every captured frame; throws when none was captured.</summary>
        public PngImage Render()
        {
            if (m_Snapshots.Count == 0) throw new InvalidOperationException("no chosen frame was simulated");
            float2 lo = float.MaxValue, hi = float.MinValue;
            foreach (var snap in m_Snapshots)
                foreach (var p in snap.Positions)
                {
                    lo = math.min(lo, Project(p));
                    hi = math.max(hi, Project(p));
                }
            float2 extent = math.max(hi - lo, 1e-3f);
            m_Scale = PanelSize * (1f - 2f * Margin) / math.max(extent.x, extent.y);
            m_Min = lo;
            m_Scale2 = (PanelSize - extent * m_Scale) * 0.5f; // centres the body in its panel
            var image = new PngImage(m_Snapshots.Count * (PanelSize + Gap) - Gap, PanelSize + LabelHeight, GizmoPictureCommand.Background);
            float3 centre = 0f;
            foreach (var p in m_Snapshots[0].Positions) centre += p;
            centre /= m_Snapshots[0].Positions.Length;
            for (int k = 0; k < m_Snapshots.Count; k++) DrawPanel(image, k, m_Snapshots[k], centre);
            return image;
        }

        void DrawPanel(PngImage image, int k, Snapshot snap, float3 centre)
        {
            int left = k * (PanelSize + Gap);
            image.Rect(new float2(left, 0), new float2(left + PanelSize, LabelHeight), new float4(0.15f, 0.15f, 0.15f, 1f));
            image.Text(string.Format(CultureInfo.InvariantCulture, "{0:0.00} s", snap.Time), new float2(left + PanelSize / 2f, LabelHeight / 2f), 2, Label);
            float depth = math.dot(centre, m_Forward);
            float2 Unproject(float2 pixel, out float3 world)
            {
                float2 s = new float2(pixel.x - left - m_Scale2.x, LabelHeight + PanelSize - m_Scale2.y - pixel.y) / m_Scale + m_Min;
                world = s.x * m_Right + s.y * m_Up + depth * m_Forward;
                return s;
            }
            foreach (var c in m_Colliders)
            {
                if (c.Type == ColliderType.Plane)
                {
                    float3 n = math.mul(c.Rotation, new float3(0f, 1f, 0f));
                    for (int y = LabelHeight; y < LabelHeight + PanelSize; y++)
                        for (int x = left; x < left + PanelSize; x++)
                        {
                            Unproject(new float2(x + 0.5f, y + 0.5f), out var w);
                            if (math.dot(w - c.Position, n) < 0f) image.Set(x, y, Ground);
                        }
                }
                else if (c.Type == ColliderType.Sphere) Circle(image, ToPixel(k, c.Position), c.Radius * m_Scale, ColliderLine);
                else if (c.Type == ColliderType.Capsule)
                {
                    float3 axis = math.mul(c.Rotation, new float3(0f, c.HalfHeight, 0f));
                    Circle(image, ToPixel(k, c.Position + axis), c.Radius * m_Scale, ColliderLine);
                    Circle(image, ToPixel(k, c.Position - axis), c.Radius * m_Scale, ColliderLine);
                }
                else if (c.Type == ColliderType.Box)
                {
                    var corners = new float2[8];
                    for (int i = 0; i < 8; i++)
                        corners[i] = ToPixel(k, c.Position + math.mul(c.Rotation, c.HalfExtents * new float3((i & 1) != 0 ? 1 : -1, (i & 2) != 0 ? 1 : -1, (i & 4) != 0 ? 1 : -1)));
                    for (int i = 0; i < 8; i++)
                        for (int bit = 1; bit < 8; bit <<= 1)
                            if ((i & bit) == 0) image.Line(corners[i], corners[i | bit], 0.75f, ColliderLine);
                }
            }
            foreach (var t in m_Triangles) Triangle(image, ToPixel(k, snap.Positions[t.x]), ToPixel(k, snap.Positions[t.y]), ToPixel(k, snap.Positions[t.z]), Surface, left);
            float half = snap.Positions.Length > 2000 ? 0.6f : 1f;
            for (int s = 0; s < m_Sticks.Length; s++)
            {
                if (!StrainColors.IsDrawn(snap.Kinds[s])) continue;
                float3 a = snap.Positions[m_Sticks[s].x], b = snap.Positions[m_Sticks[s].y];
                image.Line(ToPixel(k, a), ToPixel(k, b), half, StrainColors.BinColor(StrainColors.Bin(StrainColors.Strain(a, b, m_Rest[s]))));
            }
            bool dots = snap.Positions.Length > 400;
            float arm = snap.Positions.Length > 100 ? 2f : 3f;
            foreach (var p in snap.Positions)
            {
                float2 q = ToPixel(k, p);
                if (dots) image.Set((int)q.x, (int)q.y, StrainColors.Particle);
                else
                {
                    image.Line(q - new float2(arm, 0f), q + new float2(arm, 0f), 0.5f, StrainColors.Particle);
                    image.Line(q - new float2(0f, arm), q + new float2(0f, arm), 0.5f, StrainColors.Particle);
                }
            }
            foreach (int pin in m_Pins ?? Array.Empty<int>())
            {
                float2 q = ToPixel(k, snap.Positions[pin]);
                image.Rect(q - 3.5f, q + 3.5f, StrainColors.Pin);
            }
        }

        static void Circle(PngImage image, float2 c, float r, float4 colour)
        {
            int n = Math.Max(12, (int)(r * 0.8f));
            for (int i = 0; i < n; i++)
            {
                float a0 = 2f * math.PI * i / n, a1 = 2f * math.PI * (i + 1) / n;
                image.Line(c + r * new float2(math.cos(a0), math.sin(a0)), c + r * new float2(math.cos(a1), math.sin(a1)), 0.75f, colour);
            }
        }

        /// <summary>Fills the pixels whose centres lie inside triangle abc, within the panel starting at <paramref name="left"/>.</summary>
        static void Triangle(PngImage image, float2 a, float2 b, float2 c, float4 colour, int left)
        {
            int x0 = Math.Max(left, (int)math.floor(math.cmin(new float3(a.x, b.x, c.x)))), x1 = Math.Min(left + PanelSize - 1, (int)math.ceil(math.cmax(new float3(a.x, b.x, c.x))));
            int y0 = Math.Max(LabelHeight, (int)math.floor(math.cmin(new float3(a.y, b.y, c.y)))), y1 = Math.Min(image.Height - 1, (int)math.ceil(math.cmax(new float3(a.y, b.y, c.y))));
            float Edge(float2 p, float2 q, float2 r) => (q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x);
            float area = Edge(a, b, c);
            if (math.abs(area) < 1e-6f) return;
            for (int y = y0; y <= y1; y++)
                for (int x = x0; x <= x1; x++)
                {
                    var p = new float2(x + 0.5f, y + 0.5f);
                    float w0 = Edge(b, c, p) / area, w1 = Edge(c, a, p) / area, w2 = Edge(a, b, p) / area;
                    if (w0 >= 0f && w1 >= 0f && w2 >= 0f) image.Set(x, y, colour);
                }
        }

        /// <summary>Renders and writes the PNG; returns its size in pixels.</summary>
        public (int width, int height) Save()
        {
            var image = Render();
            image.Save(m_Path);
            return (image.Width, image.Height);
        }

        /// <summary>
        /// Renders the frames and writes them as an animated GIF, one panel a picture (same view and scale in all), each
        /// shown for <paramref name="secondsPerPicture"/> (at least 0.02 s: GIF delays are in 1/100 s, and viewers slow
        /// shorter ones down), looping (Sdcb.SimdCodecs.Gif). Returns the pictures written.
        /// </summary>
        public int SaveGif(double secondsPerPicture)
        {
            var strip = Render();
            int height = strip.Height;
            var duration = TimeSpan.FromSeconds(Math.Max(0.02, Math.Round(secondsPerPicture, 2)));
            var pictures = new List<Sdcb.SimdCodecs.Gif.GifAnimationFrame>();
            for (int panel = 0; panel < PanelCount; panel++)
            {
                var rgba = new byte[PanelSize * height * 4];
                for (int y = 0; y < height; y++)
                    for (int x = 0; x < PanelSize; x++)
                    {
                        var (r, g, b) = strip.Get(panel * (PanelSize + Gap) + x, y);
                        int i = 4 * (y * PanelSize + x);
                        rgba[i] = r;
                        rgba[i + 1] = g;
                        rgba[i + 2] = b;
                        rgba[i + 3] = 255;
                    }
                pictures.Add(new Sdcb.SimdCodecs.Gif.GifAnimationFrame(rgba, duration));
            }
            File.WriteAllBytes(m_Path, Sdcb.SimdCodecs.Gif.GifEncoder.EncodeAnimation(pictures, PanelSize, height, 4,
                new Sdcb.SimdCodecs.Gif.GifEncodeOptions { LoopCount = 0 }));
            return pictures.Count;
        }
    }
}
