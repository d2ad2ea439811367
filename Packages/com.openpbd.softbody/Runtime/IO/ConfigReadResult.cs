using System.Collections.Generic;

namespace OpenPbd.IO
{
    /// <summary>What reading a configuration produced: the model (null when there were errors), the errors and the warnings.</summary>
    public sealed class ConfigReadResult
    {
        public ConfigReadResult(ParticleConfig config, List<ConfigMessage> errors, List<ConfigMessage> warnings)
        {
            Config = errors.Count == 0 ? config : null;
            Errors = errors;
            Warnings = warnings;
        }

        /// <summary>The configuration, or null when any error was found: nothing half-built is returned.</summary>
        public ParticleConfig Config { get; }

        public IReadOnlyList<ConfigMessage> Errors { get; }
        public IReadOnlyList<ConfigMessage> Warnings { get; }
        public bool Succeeded => Config != null;
    }
}
