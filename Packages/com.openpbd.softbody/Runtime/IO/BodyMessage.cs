namespace OpenPbd.IO
{
    /// <summary>A warning or error of either reader, with file, line and column.</summary>
    public struct BodyMessage
    {
        public string Source;
        public int Line;
        public int Column;
        public string Message;

        public override string ToString() => $"{Source}({Line},{Column}): {Message}";
    }
}
