using System;
using NUnit.Framework;
using NUnit.Framework.Interfaces;

namespace UnityEngine.TestTools.Harness
{
    /// <summary>
    /// Harness-only (not Unity API): applied to a test assembly, gives every test the log scope Unity's test
    /// runner gives it, so that LogAssert and unhandled Debug.LogError behave as in the Unity Test Framework.
    /// </summary>
    [AttributeUsage(AttributeTargets.Assembly | AttributeTargets.Class | AttributeTargets.Method)]
    public sealed class UnityLogScopeAttribute : Attribute, ITestAction
    {
        public ActionTargets Targets => ActionTargets.Test;

        public void BeforeTest(ITest test) => LogScope.Current.Begin();

        public void AfterTest(ITest test)
        {
            string failure = LogScope.Current.End();
            if (failure != null) Assert.Fail(failure);
        }
    }
}
