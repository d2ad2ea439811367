using System.Collections;
using System.Collections.Generic;
using OpenPbd.Assets;
using OpenPbd.Components;
using OpenPbd.IO;
using UnityEngine;

namespace OpenPbd.Tests.Components
{
    /// <summary>
    /// What the component tests build: fixed 20 ms frames and fixed steps (captureDeltaTime, as real Unity honours it),
    /// GameObjects destroyed and Time and Physics settings restored afterwards.
    /// </summary>
    public sealed class SoftbodyScene : System.IDisposable
    {
        public const float Step = 0.02f;
        readonly List<Object> m_Objects = new List<Object>();
        readonly float m_Capture, m_Fixed;
        readonly Vector3 m_Gravity;

        public SoftbodyScene()
        {
            m_Capture = Time.captureDeltaTime;
            m_Fixed = Time.fixedDeltaTime;
            m_Gravity = Physics.gravity;
            Time.captureDeltaTime = Step;
            Time.fixedDeltaTime = Step;
        }

        public void Dispose()
        {
            foreach (var o in m_Objects) if (o != null) Object.DestroyImmediate(o);
            Time.captureDeltaTime = m_Capture;
            Time.fixedDeltaTime = m_Fixed;
            Physics.gravity = m_Gravity;
        }

        public T Track<T>(T o) where T : Object { m_Objects.Add(o); return o; }

        /// <summary>The sleeping tests' body settings: particles of 3 cm radius, 20 substeps, sleeping as given.</summary>
        public static SoftbodySettings SleepTestSettings(bool sleeping = true)
        {
            var s = SoftbodySettings.Default;
            s.particleRadius = 0.03f;
            s.substeps = 20;
            s.sleeping = sleeping;
            return s;
        }

        /// <summary>A static box collider whose top face is at <paramref name="top"/>.</summary>
        public BoxCollider Ground(Vector3 top, float size = 10f)
        {
            var go = Track(new GameObject("ground"));
            go.transform.position = top - new Vector3(0f, 0.5f, 0f);
            var box = go.AddComponent<BoxCollider>();
            box.size = new Vector3(size, 1f, size);
            return box;
        }

        /// <summary>A body from configuration text (JSON or JBeam) at <paramref name="position"/>, with <paramref name="settings"/>.</summary>
        public Softbody Body(string text, BodyFormat format, Vector3 position, SoftbodySettings settings)
        {
            var asset = Track(SoftbodyConfigAsset.Create(text, "test." + (format == BodyFormat.Json ? "json" : "jbeam"), format, out _));
            var go = Track(new GameObject("softbody"));
            go.SetActive(false); // configure before OnEnable builds it
            go.transform.position = position;
            var body = go.AddComponent<Softbody>();
            body.source = new SoftbodySource { kind = SoftbodySourceKind.ConfigAsset, configAsset = asset };
            body.settings = settings;
            go.SetActive(true);
            return body;
        }

        /// <summary>A lattice body inside a cube mesh of edge <paramref name="size"/> at <paramref name="position"/>.</summary>
        public Softbody Cube(Vector3 position, float size, float spacing, float compliance, SoftbodySettings settings)
        {
            var go = Track(new GameObject("jelly"));
            go.SetActive(false);
            go.transform.position = position;
            go.AddComponent<MeshFilter>().sharedMesh = Track(CubeMesh(size));
            var body = go.AddComponent<Softbody>();
            body.source = new SoftbodySource { kind = SoftbodySourceKind.MeshLattice, latticeSpacing = spacing, latticeDensity = 100f, latticeCompliance = compliance };
            body.settings = settings;
            go.SetActive(true);
            return body;
        }

        /// <summary>A closed cube of edge <paramref name="size"/> centred on the origin: 8 vertices, 12 outward triangles.</summary>
        public static Mesh CubeMesh(float size)
        {
            float h = size * 0.5f;
            var v = new Vector3[8];
            for (int i = 0; i < 8; i++) v[i] = new Vector3((i & 1) == 0 ? -h : h, (i & 2) == 0 ? -h : h, (i & 4) == 0 ? -h : h);
            var t = new[]
            {
                0, 2, 1, 1, 2, 3, // -z
                4, 5, 6, 5, 7, 6, // +z
                0, 1, 4, 1, 5, 4, // -y
                2, 6, 3, 3, 6, 7, // +y
                0, 4, 2, 2, 4, 6, // -x
                1, 3, 5, 3, 7, 5, // +x
            };
            return new Mesh { name = "cube", vertices = v, triangles = t };
        }

        /// <summary>Waits for <paramref name="n"/> fixed steps (a [UnityTest] yields it).</summary>
        public static IEnumerator FixedSteps(int n)
        {
            for (int i = 0; i < n; i++) yield return new WaitForFixedUpdate();
        }

        /// <summary>The mean world position of the body's particles.</summary>
        public static Vector3 Centroid(Softbody body)
        {
            Vector3 sum = Vector3.zero;
            for (int i = 0; i < body.ParticleCount; i++) sum += body.GetPosition(i);
            return sum / body.ParticleCount;
        }

        /// <summary>The lowest world y of the body's particles.</summary>
        public static float Lowest(Softbody body)
        {
            float y = float.PositiveInfinity;
            for (int i = 0; i < body.ParticleCount; i++) y = Mathf.Min(y, body.GetPosition(i).y);
            return y;
        }
    }
}
