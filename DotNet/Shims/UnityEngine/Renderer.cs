namespace UnityEngine
{
    /// <summary>Shim of UnityEngine.Renderer: enabled.</summary>
    public class Renderer : Component
    {
        public bool enabled { get; set; } = true;
    }

    /// <summary>
    /// Shim of UnityEngine.SkinnedMeshRenderer: bones, rootBone and sharedMesh, and BakeMesh, which skins on the CPU as
    /// Unity documents: each vertex is v' = sum_k w_k (bones[b_k].localToWorldMatrix * sharedMesh.bindposes[b_k]) v, its
    /// normal the same blend of the 3x3 parts, and the result is stored relative to this renderer's Transform: its position
    /// and rotation, and its scale too when useScale is true.
    /// </summary>
    public class SkinnedMeshRenderer : Renderer
    {
        Transform[] m_Bones = new Transform[0];

        public Transform[] bones
        {
            get => (Transform[])m_Bones.Clone();
            set => m_Bones = (Transform[])(value ?? new Transform[0]).Clone();
        }

        public Transform rootBone { get; set; }
        public Mesh sharedMesh { get; set; }
        public bool updateWhenOffscreen { get; set; }

        public void BakeMesh(Mesh mesh) => BakeMesh(mesh, false);

        public void BakeMesh(Mesh mesh, bool useScale)
        {
            if (mesh == null) throw new System.ArgumentNullException(nameof(mesh));
            var source = sharedMesh;
            if (source == null) return;
            Vector3[] vertices = source.vertices, normals = source.normals;
            BoneWeight[] weights = source.boneWeights;
            Matrix4x4[] bindposes = source.bindposes;
            var skin = new Matrix4x4[m_Bones.Length];
            for (int b = 0; b < skin.Length; b++)
                skin[b] = m_Bones[b] != null && b < bindposes.Length ? m_Bones[b].localToWorldMatrix * bindposes[b] : Matrix4x4.identity;
            Matrix4x4 toRenderer = Matrix4x4.TRS(transform.position, transform.rotation, useScale ? transform.lossyScale : Vector3.one).inverse;
            var outVertices = new Vector3[vertices.Length];
            var outNormals = new Vector3[normals.Length];
            for (int v = 0; v < vertices.Length; v++)
            {
                Matrix4x4 m = weights.Length == vertices.Length ? Blend(skin, weights[v]) : Matrix4x4.identity;
                m = toRenderer * m;
                outVertices[v] = m.MultiplyPoint3x4(vertices[v]);
                if (normals.Length == vertices.Length) outNormals[v] = m.MultiplyVector(normals[v]).normalized;
            }
            mesh.vertices = outVertices;
            mesh.normals = outNormals;
            mesh.triangles = source.triangles;
        }

        static Matrix4x4 Blend(Matrix4x4[] skin, BoneWeight w)
        {
            var m = new Matrix4x4();
            Add(ref m, skin, w.boneIndex0, w.weight0);
            Add(ref m, skin, w.boneIndex1, w.weight1);
            Add(ref m, skin, w.boneIndex2, w.weight2);
            Add(ref m, skin, w.boneIndex3, w.weight3);
            return m;
        }

        static void Add(ref Matrix4x4 m, Matrix4x4[] skin, int bone, float weight)
        {
            if (weight == 0f || bone < 0 || bone >= skin.Length) return;
            for (int i = 0; i < 16; i++) m[i] += weight * skin[bone][i];
        }
    }
}
