using System;

namespace UnityEngine
{
    /// <summary>Shim of UnityEngine.Behaviour: a component that can be enabled.</summary>
    public class Behaviour : Component
    {
        public bool enabled { get; set; } = true;
        public bool isActiveAndEnabled => enabled && !m_Destroyed;
    }

    /// <summary>Shim of UnityEngine.MonoBehaviour. Its OnDestroy message is sent when it or its GameObject is destroyed.</summary>
    public class MonoBehaviour : Behaviour
    {
        internal override void OnDestroyInternal()
        {
            if (m_Destroyed) return;
            base.OnDestroyInternal();
            SendOnDestroy();
        }

        internal void SendOnDestroy() =>
            GetType().GetMethod("OnDestroy", System.Reflection.BindingFlags.Instance | System.Reflection.BindingFlags.Public | System.Reflection.BindingFlags.NonPublic, null, Type.EmptyTypes, null)
                ?.Invoke(this, null);
    }

    /// <summary>Shim of UnityEngine.RequireComponent: AddComponent adds the required components first.</summary>
    [AttributeUsage(AttributeTargets.Class, AllowMultiple = true)]
    public sealed class RequireComponent : Attribute
    {
        public Type m_Type0, m_Type1, m_Type2;
        public RequireComponent(Type requiredComponent) { m_Type0 = requiredComponent; }
        public RequireComponent(Type requiredComponent, Type requiredComponent2) { m_Type0 = requiredComponent; m_Type1 = requiredComponent2; }
        public RequireComponent(Type requiredComponent, Type requiredComponent2, Type requiredComponent3) { m_Type0 = requiredComponent; m_Type1 = requiredComponent2; m_Type2 = requiredComponent3; }
    }

    /// <summary>Shim of UnityEngine.DisallowMultipleComponent.</summary>
    [AttributeUsage(AttributeTargets.Class, Inherited = false)]
    public sealed class DisallowMultipleComponent : Attribute { }

    /// <summary>Shim of UnityEngine.AddComponentMenu.</summary>
    public sealed class AddComponentMenu : Attribute
    {
        public AddComponentMenu(string menuName) { componentMenu = menuName; }
        public string componentMenu { get; }
    }

    /// <summary>Shim of UnityEngine.TooltipAttribute.</summary>
    [AttributeUsage(AttributeTargets.Field, Inherited = true, AllowMultiple = false)]
    public class TooltipAttribute : PropertyAttribute
    {
        public readonly string tooltip;
        public TooltipAttribute(string tooltip) { this.tooltip = tooltip; }
    }

    /// <summary>Shim of UnityEngine.RangeAttribute.</summary>
    [AttributeUsage(AttributeTargets.Field, Inherited = true, AllowMultiple = false)]
    public sealed class RangeAttribute : PropertyAttribute
    {
        public readonly float min, max;
        public RangeAttribute(float min, float max) { this.min = min; this.max = max; }
    }

    /// <summary>Shim of UnityEngine.PropertyAttribute.</summary>
    [AttributeUsage(AttributeTargets.Field, Inherited = true, AllowMultiple = false)]
    public abstract class PropertyAttribute : Attribute { }
}
