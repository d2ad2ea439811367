using System;
using System.Collections.Generic;
using System.IO;
using System.Runtime.ExceptionServices;
using System.Threading;
using Newtonsoft.Json;

namespace OpenPbd.IO.Json
{
    /// <summary>One token as Newtonsoft's tokenizer gave it: its type, value, and the line and column after it.</summary>
    struct JsonTokenRecord
    {
        public JsonToken Token;
        public object Value;
        public int Line, Column;
    }

    /// <summary>
    /// A run of tokens, and, in the last one, how the text ended: cleanly (Read returned false) or with the exception the
    /// tokenizer threw, with where the tokenizer stood and whether the text had run out.
    /// </summary>
    sealed class JsonTokenChunk
    {
        public readonly JsonTokenRecord[] Tokens;
        public int Count;
        public bool Ended;
        public ExceptionDispatchInfo Error;
        public int EndLine, EndColumn;
        public bool SawEnd;
        public long CharsRead;
        /// <summary>Bytes of the source consumed when the chunk was filled (-1 when not known).</summary>
        public long Bytes;

        public JsonTokenChunk(int size) { Tokens = new JsonTokenRecord[size]; }

        public bool IsLast => Ended || Error != null;
    }

    /// <summary>
    /// Newtonsoft's tokenizer over a text, giving its tokens in chunks. From <see cref="ParticleConfigReader.BackgroundTokenizerBytes"/>
    /// on, a second thread tokenizes ahead while the caller reads the chunks (a bounded pipe of a few chunks, so memory
    /// stays flat), and the two overlap; otherwise, or where threads cannot be started, the caller fills each chunk itself.
    /// The tokens, values, locations and errors are the same either way: only which thread ran the tokenizer differs.
    /// Nothing here calls back: progress is the caller's, from <see cref="JsonTokenChunk.Bytes"/>.
    /// </summary>
    sealed class JsonTokenSource : IDisposable
    {
        /// <summary>Tokens per chunk: few handoffs between the threads (each a lock and maybe a wake-up); small when the caller fills its own.</summary>
        const int PipeChunkSize = 16384, PipeChunks = 3, OwnChunkSize = 1024;

        /// <summary>A chunk also ends once this many characters were read for it, so that progress (per chunk) comes at least this often between tokens.</summary>
        const long CharsPerChunk = 256 * 1024;

        readonly CountingReader m_Text;
        readonly Tokenizer m_Reader;
        readonly Func<long> m_BytesRead;
        readonly JsonTokenChunk m_Own;            // the chunk the caller fills, without a thread
        readonly Queue<JsonTokenChunk> m_Full, m_Free;
        readonly Thread m_Thread;
        Exception m_Fault;                         // the producer failed outside the tokenizer (not expected)
        bool m_Stop;

        public JsonTokenSource(TextReader text, Func<long> bytesRead, JsonNameTable names, bool background)
        {
            m_Text = new CountingReader(text);
            m_BytesRead = bytesRead;
            m_Reader = new Tokenizer(m_Text)
            {
                MaxDepth = JsonCursor.MaxDepth,
                DateParseHandling = DateParseHandling.None,
                FloatParseHandling = FloatParseHandling.Double,
                PropertyNameTable = names,
            };
            if (background)
            {
                m_Full = new Queue<JsonTokenChunk>(PipeChunks);
                m_Free = new Queue<JsonTokenChunk>(PipeChunks);
                for (int i = 0; i < PipeChunks; i++) m_Free.Enqueue(new JsonTokenChunk(PipeChunkSize));
                m_Thread = StartProducer();
            }
            if (m_Thread == null) m_Own = new JsonTokenChunk(OwnChunkSize);
        }

        /// <summary>The producer thread, started; null where threads cannot be started, and the caller tokenizes.</summary>
        Thread StartProducer()
        {
#if UNITY_WEBGL && !UNITY_EDITOR
            return null; // no threads in a WebGL player
#else
            var thread = new Thread(Produce) { IsBackground = true, Name = "OpenPBD JSON tokenizer" };
            try { thread.Start(); }
            catch (Exception) // Mono and IL2CPP throw a plain SystemException ("Thread creation failed.") where threads are missing
            {
                return null;
            }
            return thread;
#endif
        }

        /// <summary>
        /// The chunk after <paramref name="done"/> (null at the start), which the caller is finished with; not to be called
        /// after a chunk that <see cref="JsonTokenChunk.IsLast"/>.
        /// </summary>
        public JsonTokenChunk Next(JsonTokenChunk done)
        {
            if (m_Thread == null)
            {
                Fill(m_Own);
                return m_Own;
            }
            lock (m_Full)
            {
                if (done != null)
                {
                    m_Free.Enqueue(done);
                    Monitor.PulseAll(m_Full);
                }
                while (m_Full.Count == 0 && m_Fault == null) Monitor.Wait(m_Full);
                if (m_Full.Count == 0) ExceptionDispatchInfo.Capture(m_Fault).Throw();
                return m_Full.Dequeue();
            }
        }

        void Produce()
        {
            try
            {
                while (true)
                {
                    JsonTokenChunk chunk;
                    lock (m_Full)
                    {
                        while (m_Free.Count == 0 && !m_Stop) Monitor.Wait(m_Full);
                        if (m_Stop) return;
                        chunk = m_Free.Dequeue();
                    }
                    Fill(chunk);
                    lock (m_Full)
                    {
                        m_Full.Enqueue(chunk);
                        Monitor.PulseAll(m_Full);
                    }
                    if (chunk.IsLast) return;
                }
            }
            catch (Exception e) // an exception escaping a thread would end the process: the caller gets it instead
            {
                lock (m_Full)
                {
                    m_Fault = e;
                    Monitor.PulseAll(m_Full);
                }
            }
        }

        /// <summary>Fills <paramref name="chunk"/> with the next tokens; the tokenizer's exception, if any, is kept in it.</summary>
        void Fill(JsonTokenChunk chunk)
        {
            chunk.Count = 0;
            chunk.Ended = false;
            chunk.Error = null;
            try { chunk.Ended = Copy(m_Reader, m_Text, chunk); }
            catch (Exception e) { chunk.Error = ExceptionDispatchInfo.Capture(e); }
            if (chunk.IsLast)
            {
                chunk.EndLine = m_Reader.LineNumber;
                chunk.EndColumn = m_Reader.LinePosition;
                chunk.SawEnd = m_Text.SawEnd;
                chunk.CharsRead = m_Text.CharsRead;
            }
            chunk.Bytes = m_BytesRead?.Invoke() ?? -1;
        }

        /// <summary>Copies tokens until the chunk is full or has its characters (false), or the text ends (true); no try region in this loop.</summary>
        static bool Copy(Tokenizer reader, CountingReader text, JsonTokenChunk chunk)
        {
            var tokens = chunk.Tokens;
            long stop = text.CharsRead + CharsPerChunk;
            while (chunk.Count < tokens.Length && text.CharsRead < stop)
            {
                if (!reader.Read()) return true;
                ref var t = ref tokens[chunk.Count++];
                t.Token = reader.TokenType;
                t.Value = reader.Value;
                t.Line = reader.LineNumber;
                t.Column = reader.LinePosition;
            }
            return false;
        }

        /// <summary>Stops the producer (waiting for the chunk it is filling: a text reader that blocks holds this up), then closes the text.</summary>
        public void Dispose()
        {
            if (m_Thread != null)
            {
                lock (m_Full)
                {
                    m_Stop = true;
                    Monitor.PulseAll(m_Full);
                }
                m_Thread.Join();
            }
            ((IDisposable)m_Reader).Dispose();
        }

        /// <summary>
        /// Newtonsoft's tokenizer as a sealed type, so that the calls per token (Read, TokenType, Value, LineNumber,
        /// LinePosition) are direct and its small getters inline, where calls through <see cref="JsonTextReader"/> stay
        /// virtual without a profile-guided JIT (Unity's Mono and IL2CPP, the harness's benchmarks).
        /// </summary>
        sealed class Tokenizer : JsonTextReader
        {
            public Tokenizer(TextReader text) : base(text) { }
        }

        /// <summary>Passes the text through, noting how many characters were read and whether its end was reached.</summary>
        sealed class CountingReader : TextReader
        {
            readonly TextReader m_Inner;

            public CountingReader(TextReader inner) { m_Inner = inner; }

            public long CharsRead { get; private set; }
            public bool SawEnd { get; private set; }

            public override int Peek() => m_Inner.Peek();

            public override int Read()
            {
                int c = m_Inner.Read();
                Count(c < 0 ? 0 : 1);
                return c;
            }

            public override int Read(char[] buffer, int index, int count)
            {
                int n = m_Inner.Read(buffer, index, count);
                Count(n);
                return n;
            }

            void Count(int n)
            {
                if (n == 0) SawEnd = true;
                else CharsRead += n;
            }

            protected override void Dispose(bool disposing)
            {
                if (disposing) m_Inner.Dispose();
                base.Dispose(disposing);
            }
        }
    }
}
