namespace UnityEngine
{
    /// <summary>
    /// Shim of UnityEngine.Time. The frame clock advances only when the test runner's coroutine stepper
    /// steps a frame; each frame lasts captureDeltaTime, or 1/60 s when captureDeltaTime is 0.
    /// </summary>
    public static class Time
    {
        public const float DefaultFrameTime = 1f / 60f;

        public static float deltaTime { get; private set; } = DefaultFrameTime;
        public static float time { get; private set; }
        public static int frameCount { get; private set; }
        public static float fixedDeltaTime { get; set; } = 0.02f;
        public static float captureDeltaTime { get; set; }

        internal static void StepFrame()
        {
            deltaTime = captureDeltaTime > 0f ? captureDeltaTime : DefaultFrameTime;
            time += deltaTime;
            frameCount++;
        }
    }
}
