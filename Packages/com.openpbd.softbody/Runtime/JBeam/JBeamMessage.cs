namespace OpenPbd.JBeam
{
    /// <summary>A warning or error about JBeam text: file, 1-based line and column, and what is wrong.</summary>
    public sealed class JBeamMessage
    {
        public JBeamMessage(string source, int line, int column, string message)
        {
            Source = source;
            Line = line;
            Column = column;
            Message = message;
        }

        public string Source { get; }
        public int Line { get; }
        public int Column { get; }
        public string Message { get; }

        /// <summary><c>source(line,column): message</c>.</summary>
        public override string ToString() => $"{Source}({Line},{Column}): {Message}";
    }
}
