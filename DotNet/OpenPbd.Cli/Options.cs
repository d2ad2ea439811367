using System;
using System.Collections.Generic;
using System.Globalization;

namespace OpenPbd.Cli
{
    /// <summary>
    /// Positional arguments, --name value options and --flag flags; a bad or unknown option is a UsageException. An option
    /// given twice keeps its last value (<see cref="String"/>), and a flag given twice is as given once: repeating either is
    /// accepted; <see cref="All"/> gives every value of a repeatable option (--slot).
    /// </summary>
    sealed class Options
    {
        readonly Dictionary<string, string> m_Values = new Dictionary<string, string>();
        readonly Dictionary<string, List<string>> m_All = new Dictionary<string, List<string>>();
        readonly HashSet<string> m_Flags = new HashSet<string>();
        public readonly List<string> Positional = new List<string>();

        /// <summary>Reads <paramref name="args"/>, which may hold the options <paramref name="known"/> (each with a value) and no flags.</summary>
        public Options(IEnumerable<string> args, params string[] known) : this(args, new string[0], known) { }

        /// <summary>Reads <paramref name="args"/>, which may hold the flags <paramref name="flags"/> (without a value) and the options <paramref name="known"/>.</summary>
        public Options(IEnumerable<string> args, string[] flags, params string[] known)
        {
            using var e = args.GetEnumerator();
            while (e.MoveNext())
            {
                var a = e.Current;
                if (!a.StartsWith("--")) { Positional.Add(a); continue; }
                var name = a.Substring(2);
                if (Array.IndexOf(flags, name) >= 0) { m_Flags.Add(name); continue; }
                if (Array.IndexOf(known, name) < 0) throw new UsageException($"unknown option {a}");
                if (!e.MoveNext()) throw new UsageException($"{a} needs a value");
                m_Values[name] = e.Current;
                if (!m_All.TryGetValue(name, out var all)) m_All[name] = all = new List<string>();
                all.Add(e.Current);
            }
        }

        /// <summary>Every value given for --<paramref name="name"/>, in order (empty when not given).</summary>
        public IReadOnlyList<string> All(string name) => m_All.TryGetValue(name, out var v) ? v : (IReadOnlyList<string>)new string[0];

        /// <summary>Whether the flag --<paramref name="name"/> was given (once or more).</summary>
        public bool Flag(string name) => m_Flags.Contains(name);

        public string String(string name) => m_Values.TryGetValue(name, out var v) ? v : null;

        public int? Int(string name, int min, int max = int.MaxValue)
        {
            if (!m_Values.TryGetValue(name, out var v)) return null;
            if (!int.TryParse(v, NumberStyles.Integer, CultureInfo.InvariantCulture, out int i) || i < min || i > max)
                throw new UsageException(max == int.MaxValue ? $"--{name} must be an integer >= {min}, got '{v}'" : $"--{name} must be an integer in [{min}, {max}], got '{v}'");
            return i;
        }

        public float? PositiveFloat(string name, float min = 0f)
        {
            if (!m_Values.TryGetValue(name, out var v)) return null;
            if (!float.TryParse(v, NumberStyles.Float, CultureInfo.InvariantCulture, out float f) || !(f > min) || float.IsInfinity(f))
                throw new UsageException(min > 0f ? $"--{name} must be a number above {min:G3}, got '{v}'" : $"--{name} must be a positive number, got '{v}'");
            return f;
        }
    }

    sealed class UsageException : Exception
    {
        public UsageException(string message) : base(message) { }
    }
}
