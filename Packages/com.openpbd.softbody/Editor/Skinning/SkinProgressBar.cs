using OpenPbd.UnityScene;
using UnityEditor;

namespace OpenPbd.Editor.Skinning
{
    /// <summary>Shows the editor's progress bar while a <see cref="Skin"/> binds its mesh (large meshes take a moment).</summary>
    [InitializeOnLoad]
    public static class SkinProgressBar
    {
        static SkinProgressBar() => Skin.BindingProgress += Show;

        static void Show(Skin skin, float progress)
        {
            if (progress >= 1f) EditorUtility.ClearProgressBar();
            else EditorUtility.DisplayProgressBar("OpenPBD Skin", $"Binding {skin.name} to its particles", progress);
        }
    }
}
