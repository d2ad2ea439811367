using System;
using System.Collections.Generic;

namespace UnityEngine
{
    /// <summary>
    /// Shim of UnityEngine.GameObject (UnityCsReference Runtime/Export/Scripting/GameObject.bindings.cs): a name, a
    /// Transform, components and an active flag. AddComponent adds the [RequireComponent] components first, refuses a
    /// second [DisallowMultipleComponent] script (logging Unity's message and returning null), and runs Awake and
    /// OnEnable at once when the GameObject is active in the hierarchy, as Unity does. SetActive sends OnEnable /
    /// OnDisable to the scripts of this object and of its children whose activeInHierarchy changes.
    /// </summary>
    public sealed class GameObject : Object
    {
        readonly List<Component> m_Components = new List<Component>();
        bool m_ActiveSelf = true;

        public GameObject() : this("New Game Object") { }

        public GameObject(string name)
        {
            this.name = name;
            transform = AddComponentInternal(new Transform());
        }

        public GameObject(string name, params Type[] components) : this(name)
        {
            foreach (var type in components) AddComponent(type);
        }

        public Transform transform { get; }

        /// <summary>The layer (0-31) used by physics layer masks.</summary>
        public int layer { get; set; }

        /// <summary>The tag ("Untagged" by default; Camera.main looks for "MainCamera").</summary>
        public string tag { get; set; } = "Untagged";

        public bool CompareTag(string tag) => this.tag == tag;

        public GameObject gameObject => this;

        public bool activeSelf => m_ActiveSelf;

        /// <summary>Active itself and all its parents (and not being destroyed).</summary>
        public bool activeInHierarchy
        {
            get
            {
                for (Transform t = transform; t != null; t = t.parent)
                    if (!t.gameObject.m_ActiveSelf || t.gameObject.m_Destroying) return false;
                return !m_Destroyed;
            }
        }

        bool m_Destroying;

        public void SetActive(bool value)
        {
            if (m_ActiveSelf == value) return;
            if (value)
            {
                m_ActiveSelf = true;
                if (activeInHierarchy) ForEachBehaviourInHierarchy(transform, b => b.Activate());
            }
            else
            {
                // The flag is cleared first, so OnDisable already sees activeInHierarchy false, as in Unity.
                var active = activeInHierarchy ? ActiveBehaviours() : null;
                m_ActiveSelf = false;
                if (active != null) foreach (var b in active) b.Deactivate(true);
            }
        }

        /// <summary>The scripts of this GameObject and of its descendants that are active in the hierarchy, parents first.</summary>
        List<MonoBehaviour> ActiveBehaviours()
        {
            var list = new List<MonoBehaviour>();
            ForEachBehaviourInHierarchy(transform, list.Add);
            return list;
        }

        /// <summary>The scripts of <paramref name="root"/>'s GameObject and of its descendants that are not inactive themselves.</summary>
        static void ForEachBehaviourInHierarchy(Transform root, Action<MonoBehaviour> action)
        {
            var go = root.gameObject;
            if (!go.m_ActiveSelf) return;
            foreach (var c in go.m_Components.ToArray()) if (c is MonoBehaviour b && !b.m_Destroyed) action(b);
            for (int i = 0; i < root.childCount; i++) ForEachBehaviourInHierarchy(root.GetChild(i), action);
        }

        /// <summary>As the GameObject moves under a new parent, its scripts follow the change of activeInHierarchy.</summary>
        internal void OnParentChanged(bool wasActiveInHierarchy)
        {
            bool now = activeInHierarchy;
            if (now == wasActiveInHierarchy) return;
            if (now) ForEachBehaviourInHierarchy(transform, b => b.Activate());
            else
            {
                // Deactivate as if the old hierarchy still held it: only the scripts that had been activated.
                foreach (var b in GetComponentsInChildren<MonoBehaviour>(true)) b.Deactivate(true);
            }
        }

        public T AddComponent<T>() where T : Component => (T)AddComponent(typeof(T));

        public Component AddComponent(Type componentType)
        {
            if (componentType == null) throw new ArgumentNullException(nameof(componentType));
            if (!typeof(Component).IsAssignableFrom(componentType) || componentType.IsAbstract)
                throw new ArgumentException($"AddComponent: the type '{componentType.Name}' is not a Component that can be added", nameof(componentType));
            if (componentType == typeof(Transform)) throw new InvalidOperationException("A GameObject already has a Transform");
            if (typeof(Renderer).IsAssignableFrom(componentType) && GetComponent<Renderer>() is Renderer renderer)
            {
                // One renderer per GameObject: Unity refuses a second (a SkinnedMeshRenderer beside a MeshRenderer, say).
                Debug.LogError($"Can't add component '{componentType.Name}' to {name} because it conflicts with the existing '{renderer.GetType().Name}' derived component!");
                return null;
            }
            if (Disallowed(componentType, out var existing, out var unique))
            {
                Debug.LogError(typeof(MonoBehaviour).IsAssignableFrom(componentType)
                    ? $"Can't add '{componentType.Name}' to {name} because a '{existing.GetType().Name}' is already added to the game object!\nA GameObject can only contain one '{unique.Name}' component."
                    : $"Can't add component '{componentType.Name}' to {name} because such a component is already added to the game object!");
                return null;
            }
            AddRequiredComponents(componentType);
            var component = AddComponentInternal((Component)Activator.CreateInstance(componentType));
            if (component is MonoBehaviour behaviour && activeInHierarchy) behaviour.Activate();
            return component;
        }

        /// <summary>
        /// Unity refuses a component when the type, or a base class, carries [DisallowMultipleComponent] and the GameObject
        /// already holds one of that class (Attributes.cs walks the base classes); built-in unique components likewise.
        /// </summary>
        bool Disallowed(Type type, out Component existing, out Type unique)
        {
            existing = null;
            unique = null;
            for (Type t = type; t != null && t != typeof(MonoBehaviour) && t != typeof(Component); t = t.BaseType)
            {
                bool single = t.IsDefined(typeof(DisallowMultipleComponent), false) || t == typeof(Rigidbody);
                if (!single) continue;
                foreach (var c in m_Components)
                    if (!c.m_Destroyed && t.IsInstanceOfType(c)) { existing = c; unique = t; return true; }
            }
            return false;
        }

        /// <summary>As Unity does for [RequireComponent]: adds each required component the GameObject lacks.</summary>
        void AddRequiredComponents(Type type)
        {
            foreach (RequireComponent require in type.GetCustomAttributes(typeof(RequireComponent), true))
                foreach (var required in new[] { require.m_Type0, require.m_Type1, require.m_Type2 })
                {
                    if (required == null || required == typeof(Transform) || m_Components.Exists(c => required.IsInstanceOfType(c) && !c.m_Destroyed)) continue;
                    AddComponent(required);
                }
        }

        T AddComponentInternal<T>(T component) where T : Component
        {
            component.m_GameObject = this;
            m_Components.Add(component);
            return component;
        }

        internal void RemoveComponentInternal(Component component) => m_Components.Remove(component);

        public T GetComponent<T>() where T : Component
        {
            foreach (var c in m_Components) if (c is T t && !c.m_Destroyed) return t;
            return null;
        }

        /// <summary>The first T on this GameObject or the nearest ancestor that has one, among active GameObjects (Unity's default).</summary>
        public T GetComponentInParent<T>() where T : Component
        {
            for (Transform t = transform; t != null; t = t.parent)
            {
                if (!t.gameObject.activeInHierarchy) continue;
                var found = t.gameObject.GetComponent<T>();
                if (found != null) return found;
            }
            return null;
        }

        /// <summary>Every live component of type T on this GameObject, in the order they were added.</summary>
        public T[] GetComponents<T>() where T : Component
        {
            var found = new List<T>();
            GetComponents(found);
            return found.ToArray();
        }

        /// <summary>Fills <paramref name="results"/> (cleared first) with the live components of type T.</summary>
        public void GetComponents<T>(List<T> results) where T : Component
        {
            results.Clear();
            foreach (var c in m_Components) if (c is T t && !c.m_Destroyed) results.Add(t);
        }

        /// <summary>Components of type T on this GameObject and its descendants, depth first; inactive descendants only with includeInactive.</summary>
        public T[] GetComponentsInChildren<T>(bool includeInactive = false) where T : Component
        {
            var found = new List<T>();
            CollectInChildren(transform, found, includeInactive);
            return found.ToArray();
        }

        static void CollectInChildren<T>(Transform t, List<T> found, bool includeInactive) where T : Component
        {
            if (!includeInactive && !t.gameObject.activeInHierarchy) return;
            foreach (var c in t.gameObject.m_Components) if (c is T typed && !c.m_Destroyed) found.Add(typed);
            for (int i = 0; i < t.childCount; i++) CollectInChildren(t.GetChild(i), found, includeInactive);
        }

        /// <summary>
        /// As Unity destroys a GameObject: every script of the hierarchy gets OnDisable first (seeing it inactive), then
        /// OnDestroy goes top-down, this GameObject's components before its children's.
        /// </summary>
        internal override void OnDestroyInternal()
        {
            if (m_Destroyed || m_Destroying) return;
            transform.Fence(true); // a scheduled transform job on this hierarchy runs first, as Unity syncs it
            var active = activeInHierarchy ? ActiveBehaviours() : null;
            MarkDestroying(transform);
            if (active != null) foreach (var b in active) b.Deactivate(true);
            DestroyTree();
            transform.parent?.RemoveChildInternal(transform);
        }

        static void MarkDestroying(Transform t)
        {
            t.gameObject.m_Destroying = true;
            for (int i = 0; i < t.childCount; i++) MarkDestroying(t.GetChild(i));
        }

        void DestroyTree()
        {
            foreach (var c in m_Components.ToArray())
                if (!(c is Transform)) c.OnDestroyInternal();
            foreach (var child in transform.DetachedChildren()) child.gameObject.DestroyTree();
            base.OnDestroyInternal();
            transform.m_Destroyed = true;
        }
    }
}
