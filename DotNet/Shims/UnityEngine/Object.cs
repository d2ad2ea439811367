using System;
using UnityEngine.Harness;

namespace UnityEngine
{
    /// <summary>
    /// Shim of UnityEngine.Object (UnityCsReference Runtime/Export/Scripting/UnityEngineObject.bindings.cs): a name, and
    /// Unity's "fake null" (a destroyed object compares equal to null). Destroy is deferred to the end of the frame, as
    /// Unity does it ("after the current Update loop, but always before rendering"), and is refused in edit mode;
    /// DestroyImmediate destroys at once.
    /// </summary>
    public class Object
    {
        internal bool m_Destroyed;
        internal bool m_DestroyQueued;

        string m_Name = string.Empty;

        /// <summary>
        /// The object's name. As in Unity ("Object.name": "Components share the same name with the game object and all
        /// attached components"; the property calls native GetName/SetName in UnityEngineObject.bindings.cs), a component's
        /// name is its GameObject's: reading it reads the GameObject's, setting it renames the GameObject.
        /// </summary>
        public string name
        {
            get => NameOf();
            set => Rename(value);
        }

        internal virtual string NameOf() => m_Name;
        internal virtual void Rename(string value) => m_Name = value ?? string.Empty;

        internal const string DestroyInEditMode = "Destroy may not be called from edit mode! Use DestroyImmediate instead.\nDestroying an object in edit mode destroys it permanently.";

        public static void Destroy(Object obj) => Destroy(obj, 0f);

        /// <summary>Destroys <paramref name="obj"/> at the end of the frame, or <paramref name="t"/> seconds (scaled time) from now.</summary>
        public static void Destroy(Object obj, float t)
        {
            if (obj is null || obj.m_Destroyed) return;
            if (!Application.isPlaying)
            {
                Debug.LogError(DestroyInEditMode);
                return;
            }
            if (RefusedTransform(obj)) return;
            PlayerLoop.QueueDestroy(obj, t);
        }

        public static void DestroyImmediate(Object obj) => DestroyImmediate(obj, false);

        public static void DestroyImmediate(Object obj, bool allowDestroyingAssets)
        {
            if (obj is null || obj.m_Destroyed) return;
            if (RefusedTransform(obj)) return;
            obj.OnDestroyInternal();
        }

        /// <summary>Unity never destroys a Transform on its own: it logs this error instead.</summary>
        static bool RefusedTransform(Object obj)
        {
            if (!(obj is Transform t)) return false;
            Debug.LogError($"Can't destroy Transform component of '{t.gameObject.name}'. If you want to destroy the game object, please call 'Destroy' on the game object instead. Destroying the transform component is not allowed.");
            return true;
        }

        internal virtual void OnDestroyInternal() => m_Destroyed = true;

        /// <summary>A copy named as Unity names it ("name(Clone)"); the shim copies the objects the package instantiates (Mesh).</summary>
        public static T Instantiate<T>(T original) where T : Object
        {
            if (original == null) throw new ArgumentException("The Object you want to instantiate is null.");
            var copy = (T)original.CloneInternal();
            copy.name = original.name + "(Clone)";
            return copy;
        }

        internal virtual Object CloneInternal() => throw new NotSupportedException($"shim: Instantiate of {GetType().Name} is not implemented");

        public static implicit operator bool(Object exists) => !(exists is null) && !exists.m_Destroyed;

        public static bool operator ==(Object x, Object y)
        {
            bool xNull = x is null || x.m_Destroyed, yNull = y is null || y.m_Destroyed;
            if (xNull || yNull) return xNull && yNull;
            return ReferenceEquals(x, y);
        }

        public static bool operator !=(Object x, Object y) => !(x == y);
        public override bool Equals(object other) => other is Object o ? this == o : other is null && m_Destroyed;
        public override int GetHashCode() => base.GetHashCode();
        public override string ToString() => $"{name} ({GetType().FullName})";
    }

    /// <summary>Shim of UnityEngine.Component: attached to one GameObject; destroying it removes it from the GameObject.</summary>
    public class Component : Object
    {
        internal GameObject m_GameObject;
        public GameObject gameObject => m_GameObject;

        internal override string NameOf() => m_GameObject != null ? m_GameObject.name : base.NameOf();
        internal override void Rename(string value)
        {
            if (m_GameObject != null) m_GameObject.name = value;
            else base.Rename(value);
        }
        public Transform transform => m_GameObject.transform;
        public T GetComponent<T>() where T : Component => m_GameObject.GetComponent<T>();
        public T[] GetComponents<T>() where T : Component => m_GameObject.GetComponents<T>();
        public void GetComponents<T>(System.Collections.Generic.List<T> results) where T : Component => m_GameObject.GetComponents(results);
        public T[] GetComponentsInChildren<T>(bool includeInactive = false) where T : Component => m_GameObject.GetComponentsInChildren<T>(includeInactive);
        public T GetComponentInParent<T>() where T : Component => m_GameObject.GetComponentInParent<T>();

        internal override void OnDestroyInternal()
        {
            base.OnDestroyInternal();
            m_GameObject?.RemoveComponentInternal(this);
        }
    }
}
