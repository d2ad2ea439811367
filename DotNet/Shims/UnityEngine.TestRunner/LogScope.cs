using System.Collections.Generic;
using System.Linq;
using System.Text.RegularExpressions;
using NUnit.Framework;

namespace UnityEngine.TestTools
{
    /// <summary>The logs and expectations of the running test, fed by Application.logMessageReceivedThreaded.</summary>
    sealed class LogScope
    {
        public static readonly LogScope Current = new LogScope();

        readonly object m_Lock = new object();
        readonly List<(LogType type, string text, Regex regex)> m_Expected = new List<(LogType, string, Regex)>();
        readonly List<(LogType type, string message)> m_Unexpected = new List<(LogType, string)>();
        public bool IgnoreFailingMessages;

        LogScope() { Application.logMessageReceivedThreaded += OnLog; }

        static bool IsFailing(LogType type) => type == LogType.Error || type == LogType.Assert || type == LogType.Exception;

        void OnLog(string condition, string stackTrace, LogType type)
        {
            lock (m_Lock)
            {
                int match = m_Expected.FindIndex(e => e.type == type && (e.regex?.IsMatch(condition) ?? e.text == condition));
                if (match >= 0) m_Expected.RemoveAt(match);
                else m_Unexpected.Add((type, condition));
            }
        }

        public void Expect(LogType type, string text, Regex regex)
        {
            lock (m_Lock) m_Expected.Add((type, text, regex));
        }

        public void AssertNoUnexpected()
        {
            lock (m_Lock)
                if (m_Unexpected.Count > 0)
                    Assert.Fail("Expected no messages, but received: " + string.Join("; ", m_Unexpected.Select(u => $"[{u.type}] {u.message}")));
        }

        public void Begin()
        {
            lock (m_Lock) { m_Expected.Clear(); m_Unexpected.Clear(); IgnoreFailingMessages = false; }
        }

        /// <summary>Ends the test's scope; returns why it fails, or null.</summary>
        public string End()
        {
            lock (m_Lock)
            {
                var problems = new List<string>();
                if (!IgnoreFailingMessages)
                    problems.AddRange(m_Unexpected.Where(u => IsFailing(u.type)).Select(u => $"Unhandled log message: '[{u.type}] {u.message}'. Use UnityEngine.TestTools.LogAssert.Expect"));
                problems.AddRange(m_Expected.Select(e => $"Expected log did not appear: [{e.type}] {e.text ?? e.regex.ToString()}"));
                m_Expected.Clear();
                m_Unexpected.Clear();
                IgnoreFailingMessages = false;
                return problems.Count == 0 ? null : string.Join("\n", problems);
            }
        }
    }
}
