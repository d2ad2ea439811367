using System;
using System.Collections;
using System.Collections.Generic;
using System.Runtime.CompilerServices;
using System.Runtime.InteropServices;
using System.Diagnostics;
using Unity.Collections.LowLevel.Unsafe;
using Unity.Jobs;

namespace Unity.Collections
{
    /// <summary>
    /// Shim of Unity.Collections.NativeArray&lt;T&gt;: a fixed-length array in unmanaged memory, freed by Dispose.
    /// Like Unity with collection checks on (ENABLE_UNITY_COLLECTIONS_CHECKS, defined except in the Bench configuration,
    /// as Unity defines it in the Editor but not in player builds), it rejects out-of-range indices
    /// (IndexOutOfRangeException) and use after Dispose (ObjectDisposedException); it always rejects managed element
    /// types, bad lengths and allocators.
    /// Copies of the struct share the same memory, as in Unity, so a job struct sees the caller's data.
    /// </summary>
    [DebuggerDisplay("Length = {Length}")]
    public unsafe struct NativeArray<T> : IDisposable, IEnumerable<T>, IEquatable<NativeArray<T>> where T : struct
    {
        [NativeDisableUnsafePtrRestriction] internal void* m_Buffer;
        internal int m_Length;
        internal Allocator m_AllocatorLabel;
        internal Lifetime m_Lifetime;

        public NativeArray(int length, Allocator allocator, NativeArrayOptions options = NativeArrayOptions.ClearMemory)
        {
            if (allocator <= Allocator.None) throw new ArgumentException("Allocator must be Temp, TempJob or Persistent", nameof(allocator));
            if (length < 0) throw new ArgumentOutOfRangeException(nameof(length), "Length must be >= 0");
            if (RuntimeHelpers.IsReferenceOrContainsReferences<T>())
                throw new InvalidOperationException($"{typeof(T)} used in NativeArray<{typeof(T)}> must be unmanaged (contain no managed types).");
            long bytes = (long)Unsafe.SizeOf<T>() * length;
            if (bytes > int.MaxValue) throw new ArgumentOutOfRangeException(nameof(length), $"Length * sizeof(T) cannot exceed {int.MaxValue} bytes");
            m_Buffer = (void*)Marshal.AllocHGlobal((IntPtr)Math.Max(bytes, 1));
            if (options == NativeArrayOptions.ClearMemory) Unsafe.InitBlockUnaligned(m_Buffer, 0, (uint)bytes);
            m_Length = length;
            m_AllocatorLabel = allocator;
            m_Lifetime = new Lifetime();
        }

        public NativeArray(T[] array, Allocator allocator) : this(array?.Length ?? throw new ArgumentNullException(nameof(array)), allocator, NativeArrayOptions.UninitializedMemory)
        {
            CopyFrom(array);
        }

        public NativeArray(NativeArray<T> array, Allocator allocator) : this(array.Length, allocator, NativeArrayOptions.UninitializedMemory)
        {
            Copy(array, this);
        }

        public int Length { [MethodImpl(MethodImplOptions.AggressiveInlining)] get => m_Length; }

        public bool IsCreated => m_Buffer != null && m_Lifetime != null && !m_Lifetime.Disposed;

        public T this[int index]
        {
            [MethodImpl(MethodImplOptions.AggressiveInlining)]
            get
            {
#if ENABLE_UNITY_COLLECTIONS_CHECKS
                if ((uint)index >= (uint)m_Length || m_Lifetime.Disposed) ThrowIndex(index);
#endif
                return Unsafe.AsRef<T>((byte*)m_Buffer + (long)index * Unsafe.SizeOf<T>());
            }
            [MethodImpl(MethodImplOptions.AggressiveInlining)]
            set
            {
#if ENABLE_UNITY_COLLECTIONS_CHECKS
                if ((uint)index >= (uint)m_Length || m_Lifetime.Disposed) ThrowIndex(index);
#endif
                Unsafe.AsRef<T>((byte*)m_Buffer + (long)index * Unsafe.SizeOf<T>()) = value;
            }
        }

        [MethodImpl(MethodImplOptions.NoInlining)]
        void ThrowIndex(int index)
        {
            CheckAlive();
            throw new IndexOutOfRangeException($"Index {index} is out of range of '{m_Length}' Length.");
        }

        void CheckAlive()
        {
            if (m_Buffer == null || m_Lifetime == null) throw new ObjectDisposedException("The NativeArray has not been allocated.");
            if (m_Lifetime.Disposed) throw new ObjectDisposedException("The NativeArray has been deallocated, it is not allowed to access it");
        }

        public void Dispose()
        {
            CheckAlive();
            m_Lifetime.Disposed = true;
            Marshal.FreeHGlobal((IntPtr)m_Buffer);
            m_Buffer = null;
            m_Length = 0;
        }

        public JobHandle Dispose(JobHandle inputDeps)
        {
            inputDeps.Complete();
            Dispose();
            return default;
        }

        public void CopyFrom(T[] array)
        {
            CheckAlive();
            if (array == null) throw new ArgumentNullException(nameof(array));
            if (array.Length != m_Length) throw new ArgumentException("source and destination length must be the same");
            for (int i = 0; i < m_Length; i++) this[i] = array[i];
        }

        public void CopyFrom(NativeArray<T> array) => Copy(array, this);

        public void CopyTo(T[] array)
        {
            CheckAlive();
            if (array == null) throw new ArgumentNullException(nameof(array));
            if (array.Length != m_Length) throw new ArgumentException("source and destination length must be the same");
            for (int i = 0; i < m_Length; i++) array[i] = this[i];
        }

        public void CopyTo(NativeArray<T> array) => Copy(this, array);

        public T[] ToArray()
        {
            var result = new T[m_Length];
            CopyTo(result);
            return result;
        }

        /// <summary>A view of [start, start + length) sharing this array's memory (not to be disposed).</summary>
        public NativeArray<T> GetSubArray(int start, int length)
        {
            CheckAlive();
            if (start < 0 || length < 0 || start + length > m_Length)
                throw new ArgumentOutOfRangeException(nameof(start), $"Sub-array [{start}, {start + length}) is out of range of '{m_Length}' Length.");
            return new NativeArray<T>
            {
                m_Buffer = (byte*)m_Buffer + (long)start * Unsafe.SizeOf<T>(),
                m_Length = length,
                m_AllocatorLabel = Allocator.None,
                m_Lifetime = m_Lifetime,
            };
        }

        public static void Copy(NativeArray<T> src, NativeArray<T> dst)
        {
            src.CheckAlive();
            dst.CheckAlive();
            if (src.Length != dst.Length) throw new ArgumentException("source and destination length must be the same");
            Copy(src, 0, dst, 0, src.Length);
        }

        public static void Copy(NativeArray<T> src, int srcIndex, NativeArray<T> dst, int dstIndex, int length)
        {
            src.CheckAlive();
            dst.CheckAlive();
            if (length < 0 || srcIndex < 0 || dstIndex < 0 || srcIndex + length > src.Length || dstIndex + length > dst.Length)
                throw new ArgumentOutOfRangeException(nameof(length), "Copy range is out of bounds");
            int size = Unsafe.SizeOf<T>();
            Buffer.MemoryCopy((byte*)src.m_Buffer + (long)srcIndex * size, (byte*)dst.m_Buffer + (long)dstIndex * size,
                (long)(dst.Length - dstIndex) * size, (long)length * size);
        }

        public Enumerator GetEnumerator() => new Enumerator(this);
        IEnumerator<T> IEnumerable<T>.GetEnumerator() => GetEnumerator();
        IEnumerator IEnumerable.GetEnumerator() => GetEnumerator();

        public bool Equals(NativeArray<T> other) => m_Buffer == other.m_Buffer && m_Length == other.m_Length;
        public override bool Equals(object obj) => obj is NativeArray<T> other && Equals(other);
        public override int GetHashCode() => ((int)(long)m_Buffer * 397) ^ m_Length;
        public static bool operator ==(NativeArray<T> left, NativeArray<T> right) => left.Equals(right);
        public static bool operator !=(NativeArray<T> left, NativeArray<T> right) => !left.Equals(right);

        /// <summary>Enumerates the elements by value.</summary>
        public struct Enumerator : IEnumerator<T>
        {
            NativeArray<T> m_Array;
            int m_Index;
            public Enumerator(NativeArray<T> array) { m_Array = array; m_Index = -1; }
            public bool MoveNext() => ++m_Index < m_Array.Length;
            public void Reset() => m_Index = -1;
            public T Current => m_Array[m_Index];
            object IEnumerator.Current => Current;
            public void Dispose() { }
        }

        /// <summary>Shared between an array and its copies and sub-arrays, so all of them see a Dispose.</summary>
        internal sealed class Lifetime { public bool Disposed; }
    }
}
