using System;

namespace UnityEngine
{
    /// <summary>Shim of UnityEngine.ScriptableObject: a data asset created with CreateInstance.</summary>
    public class ScriptableObject : Object
    {
        public static T CreateInstance<T>() where T : ScriptableObject => (T)CreateInstance(typeof(T));

        public static ScriptableObject CreateInstance(Type type)
        {
            if (!typeof(ScriptableObject).IsAssignableFrom(type)) throw new ArgumentException($"{type} is not a ScriptableObject", nameof(type));
            var instance = (ScriptableObject)Activator.CreateInstance(type, true);
            instance.name = "";
            return instance;
        }
    }

    /// <summary>Shim of UnityEngine.TextAsset: the text of an imported .txt, .json, .bytes, .xml, .csv, .yaml, .html, .fnt or .md file.</summary>
    public class TextAsset : Object
    {
        readonly string m_Text;

        public TextAsset() : this("") { }
        public TextAsset(string text) { m_Text = text ?? ""; }

        public string text => m_Text;
        public byte[] bytes => System.Text.Encoding.UTF8.GetBytes(m_Text);
        public override string ToString() => m_Text;
    }

    /// <summary>Marks a private field for Unity's serializer (UnityEngine.SerializeField).</summary>
    [AttributeUsage(AttributeTargets.Field)]
    public sealed class SerializeField : Attribute { }
}
