using OpenPbd.IO;
using UnityEngine;

namespace OpenPbd.Assets
{
    /// <summary>
    /// Loads soft-body configurations from a Resources folder by path without extension, as Resources.Load does:
    /// a .jbeam file is an imported <see cref="SoftbodyConfigAsset"/> (the Editor's JBeam importer makes it loadable); a
    /// .json file (or any TextAsset extension: .txt, .bytes, ...) loads as a TextAsset and is read as JSON when it declares
    /// "format": "openpbd-softbody", otherwise as JBeam text.
    /// </summary>
    public static class SoftbodyResources
    {
        /// <summary>The read result, or null when no such resource exists.</summary>
        public static BodyReadResult Load(string path)
        {
            var asset = Resources.Load<SoftbodyConfigAsset>(path);
            if (asset != null) return asset.Read();
            var text = Resources.Load<TextAsset>(path);
            if (text == null) return null;
            return BodyReader.ReadText(text.text, path, IsJson(text.text) ? BodyFormat.Json : BodyFormat.JBeam);
        }

        static bool IsJson(string text) => text.Contains("\"" + ParticleConfigReader.Format + "\"");
    }
}
