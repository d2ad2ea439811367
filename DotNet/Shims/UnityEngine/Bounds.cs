namespace UnityEngine
{
    /// <summary>
    /// Shim of UnityEngine.Bounds (Runtime/Export/Geometry/Bounds.cs in UnityCsReference): an axis-aligned box given by
    /// its center and extents (half the size). SetMinMax and both Encapsulate overloads round as
    /// Unity's do (extents from the corners first, then center = min + extents).
    /// </summary>
    public struct Bounds
    {
        public Vector3 center;
        public Vector3 extents;

        public Bounds(Vector3 center, Vector3 size) { this.center = center; extents = size * 0.5f; }

        public Vector3 size { get => extents * 2f; set => extents = value * 0.5f; }
        public Vector3 min => center - extents;
        public Vector3 max => center + extents;

        /// <summary>Whether <paramref name="point"/> lies inside or on the box (Bounds.Contains).</summary>
        public bool Contains(Vector3 point) =>
            point.x >= min.x && point.x <= max.x && point.y >= min.y && point.y <= max.y && point.z >= min.z && point.z <= max.z;

        public bool Intersects(Bounds bounds) =>
            min.x <= bounds.max.x && max.x >= bounds.min.x && min.y <= bounds.max.y && max.y >= bounds.min.y && min.z <= bounds.max.z && max.z >= bounds.min.z;

        /// <summary>Sets the box from its corners as Unity does: extents = (max - min) * 0.5, center = min + extents.</summary>
        public void SetMinMax(Vector3 min, Vector3 max)
        {
            extents = (max - min) * 0.5f;
            center = min + extents;
        }

        public void Encapsulate(Vector3 point) => SetMinMax(Vector3.Min(min, point), Vector3.Max(max, point));

        /// <summary>Grows the box to hold <paramref name="bounds"/>: its two corners encapsulated in turn, as Unity does.</summary>
        public void Encapsulate(Bounds bounds)
        {
            Encapsulate(bounds.center - bounds.extents);
            Encapsulate(bounds.center + bounds.extents);
        }
    }
}
