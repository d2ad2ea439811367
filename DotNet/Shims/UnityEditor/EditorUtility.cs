namespace UnityEditor
{
    /// <summary>Shim of UnityEditor.EditorUtility: the progress bar (its state is kept in <see cref="Harness.ProgressBar"/>).</summary>
    public sealed class EditorUtility
    {
        public static void DisplayProgressBar(string title, string info, float progress)
        {
            Harness.ProgressBar.Visible = true;
            Harness.ProgressBar.Title = title;
            Harness.ProgressBar.Info = info;
            Harness.ProgressBar.Progress = progress;
            Harness.ProgressBar.Updates++;
        }

        public static void ClearProgressBar() => Harness.ProgressBar.Visible = false;
    }

    /// <summary>Shim of UnityEditor.InitializeOnLoadAttribute: the class's static constructor runs when the editor loads scripts.</summary>
    [System.AttributeUsage(System.AttributeTargets.Class)]
    public class InitializeOnLoadAttribute : System.Attribute { }
}

namespace UnityEditor.Harness
{
    /// <summary>Harness-only (not Unity API): what the editor's progress bar shows.</summary>
    public static class ProgressBar
    {
        public static bool Visible;
        public static string Title, Info;
        public static float Progress;
        public static int Updates;
    }

    /// <summary>Harness-only (not Unity API): runs the [InitializeOnLoad] static constructors of an assembly, as a domain reload does.</summary>
    public static class EditorDomain
    {
        public static void InitializeOnLoad(System.Reflection.Assembly assembly)
        {
            foreach (var type in assembly.GetTypes())
                if (type.IsDefined(typeof(InitializeOnLoadAttribute), false))
                    System.Runtime.CompilerServices.RuntimeHelpers.RunClassConstructor(type.TypeHandle);
        }
    }
}
