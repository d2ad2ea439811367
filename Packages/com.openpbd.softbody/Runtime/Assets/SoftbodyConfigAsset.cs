using System.Collections.Generic;
using OpenPbd.IO;
using UnityEngine;

namespace OpenPbd.Assets
{
    /// <summary>
    /// A soft body's particle graph as an asset: the source text, its format, and the warnings and errors its import
    /// reported. The JBeam importer (Editor) creates one for each .jbeam file; <see cref="Read"/> builds the configuration.
    /// </summary>
    public sealed class SoftbodyConfigAsset : ScriptableObject
    {
        [SerializeField] BodyFormat m_Format;
        [SerializeField] string m_Text = "";
        [SerializeField] string m_SourceName = "";
        [SerializeField] string[] m_Warnings = new string[0];
        [SerializeField] string[] m_Errors = new string[0];

        public BodyFormat Format => m_Format;
        public string Text => m_Text;
        public string SourceName => m_SourceName;
        public IReadOnlyList<string> Warnings => m_Warnings;
        public IReadOnlyList<string> Errors => m_Errors;

        /// <summary>A new asset holding <paramref name="text"/>, with the messages of reading it recorded.</summary>
        public static SoftbodyConfigAsset Create(string text, string sourceName, BodyFormat format, out BodyReadResult read)
        {
            var asset = CreateInstance<SoftbodyConfigAsset>();
            asset.m_Format = format;
            asset.m_Text = text ?? "";
            asset.m_SourceName = sourceName ?? "";
            read = BodyReader.ReadText(asset.m_Text, asset.m_SourceName, format);
            asset.m_Warnings = ToStrings(read.Warnings);
            asset.m_Errors = ToStrings(read.Errors);
            return asset;
        }

        /// <summary>Reads the configuration from the stored text.</summary>
        public BodyReadResult Read() => BodyReader.ReadText(m_Text, m_SourceName, m_Format);

        static string[] ToStrings(List<ConfigMessage> messages)
        {
            var strings = new string[messages.Count];
            for (int i = 0; i < strings.Length; i++) strings[i] = messages[i].ToString();
            return strings;
        }
    }
}
