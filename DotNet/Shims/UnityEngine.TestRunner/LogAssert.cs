using System.Text.RegularExpressions;

namespace UnityEngine.TestTools
{
    /// <summary>
    /// Shim of UnityEngine.TestTools.LogAssert. As in Unity: an Error, Assert or Exception log that no
    /// Expect matched fails the running test; an Expect never matched by the end of the test fails it too.
    /// </summary>
    public static class LogAssert
    {
        public static bool ignoreFailingMessages
        {
            get => LogScope.Current.IgnoreFailingMessages;
            set => LogScope.Current.IgnoreFailingMessages = value;
        }

        public static void Expect(LogType type, string message) => LogScope.Current.Expect(type, message, null);

        public static void Expect(LogType type, Regex message) => LogScope.Current.Expect(type, null, message);

        /// <summary>Fails the test if any message was logged that no Expect matched.</summary>
        public static void NoUnexpectedReceived() => LogScope.Current.AssertNoUnexpected();
    }
}
