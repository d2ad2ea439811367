// Harness-only: gives each package test the log scope the Unity Test Framework gives it (LogAssert semantics).
[assembly: UnityEngine.TestTools.Harness.UnityLogScope]
