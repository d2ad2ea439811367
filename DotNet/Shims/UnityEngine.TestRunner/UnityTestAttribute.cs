using System;
using System.Collections;
using NUnit.Framework;
using NUnit.Framework.Interfaces;
using NUnit.Framework.Internal;
using NUnit.Framework.Internal.Builders;
using NUnit.Framework.Internal.Commands;

namespace UnityEngine.TestTools
{
    /// <summary>
    /// Shim of UnityEngine.TestTools.UnityTestAttribute: a test method returning IEnumerator that runs as a
    /// coroutine, one frame per <c>yield return null</c> (see <see cref="CoroutineStepper"/>).
    /// </summary>
    [AttributeUsage(AttributeTargets.Method, AllowMultiple = false)]
    public class UnityTestAttribute : NUnitAttribute, ISimpleTestBuilder, IImplyFixture, IWrapTestMethod
    {
        readonly NUnitTestCaseBuilder m_Builder = new NUnitTestCaseBuilder();

        public TestMethod BuildFrom(IMethodInfo method, Test suite)
        {
            TestMethod test = m_Builder.BuildTestMethod(method, suite, null);
            if (!typeof(IEnumerator).IsAssignableFrom(method.ReturnType.Type))
            {
                test.RunState = RunState.NotRunnable;
                test.Properties.Set(PropertyNames.SkipReason, "Method marked with UnityTest must return IEnumerator.");
            }
            else if (test.RunState == RunState.NotRunnable && method.GetParameters().Length == 0)
            {
                // NUnit rejects the non-void return; a UnityTest's IEnumerator is its body, not a result.
                test.RunState = RunState.Runnable;
                test.Properties[PropertyNames.SkipReason].Clear();
            }
            return test;
        }

        public TestCommand Wrap(TestCommand command) => new CoroutineTestCommand(command.Test);

        sealed class CoroutineTestCommand : TestCommand
        {
            public CoroutineTestCommand(Test test) : base(test) { }

#if UNITY_CUSTOM_NUNIT
            public override TestResult Execute(ITestExecutionContext context)
#else
            public override TestResult Execute(TestExecutionContext context)
#endif
            {
                var method = (TestMethod)Test;
                try
                {
#if UNITY_CUSTOM_NUNIT
                    object[] arguments = null; // compile-check mode only: Unity's own runner executes UnityTests there
#else
                    object[] arguments = method.Arguments;
#endif
                    var routine = (IEnumerator)method.Method.Invoke(context.TestObject, arguments);
                    CoroutineStepper.Run(routine);
                    context.CurrentResult.SetResult(ResultState.Success);
                }
                catch (Exception e)
                {
                    context.CurrentResult.RecordException(e is System.Reflection.TargetInvocationException t && t.InnerException != null ? t.InnerException : e);
                }
                return context.CurrentResult;
            }
        }
    }
}
