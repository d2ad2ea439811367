using System;
using System.Collections;
using System.Collections.Generic;

namespace UnityEngine.TestTools
{
    /// <summary>
    /// Runs a [UnityTest] coroutine frame by frame, as Unity's player loop does: every <c>yield return null</c>
    /// ends a frame (Time advances by one frame); a yielded IEnumerator runs nested to completion first.
    /// A coroutine still running after <see cref="MaxFrames"/> frames fails, like Unity's test timeout.
    /// (Harness-only type: not part of Unity's API.)
    /// </summary>
    public static class CoroutineStepper
    {
        public const int MaxFrames = 1_000_000;

        public static int Run(IEnumerator routine)
        {
            var stack = new Stack<IEnumerator>();
            stack.Push(routine);
            int frames = 0;
            while (stack.Count > 0)
            {
                IEnumerator top = stack.Peek();
                if (!top.MoveNext()) { stack.Pop(); continue; }
                if (top.Current is IEnumerator nested) { stack.Push(nested); continue; }
                if (top.Current != null)
                    throw new NotSupportedException($"The test harness cannot wait on {top.Current.GetType().Name}; yield null or an IEnumerator.");
#if !REAL_UNITY_REFERENCES
                Time.StepFrame(); // with real UnityEngine (compile-check mode) the engine owns the clock
#endif
                if (++frames > MaxFrames) throw new TimeoutException($"UnityTest did not finish within {MaxFrames} frames.");
            }
            return frames;
        }
    }
}
