using System.IO;
using OpenPbd.Assets;
using OpenPbd.IO;
using UnityEditor.AssetImporters;

namespace OpenPbd.Editor.JBeam
{
    /// <summary>
    /// Imports .jbeam files as <see cref="SoftbodyConfigAsset"/>s. The loader's warnings and errors (with file, line and
    /// column) are import warnings and errors, so Unity shows them in the importer's Inspector and the Console, and they
    /// are kept on the asset. Inside a Resources folder the asset loads with Resources.Load (see SoftbodyResources).
    /// </summary>
    [ScriptedImporter(1, "jbeam")]
    public sealed class JBeamImporter : ScriptedImporter
    {
        public override void OnImportAsset(AssetImportContext ctx)
        {
            string text = File.ReadAllText(ctx.assetPath);
            var asset = SoftbodyConfigAsset.Create(text, ctx.assetPath, BodyFormat.JBeam, out var read);
            asset.name = Path.GetFileNameWithoutExtension(ctx.assetPath);
            ctx.AddObjectToAsset("softbody", asset);
            ctx.SetMainObject(asset);
            foreach (var warning in read.Warnings) ctx.LogImportWarning(warning.ToString());
            foreach (var error in read.Errors) ctx.LogImportError(error.ToString());
        }
    }
}
