namespace RosSharp.Bridge.Types;

using System;

/// <summary>
/// Whether the frame being dispatched on this thread held Python's bare <c>NaN</c>,
/// <c>Infinity</c> or <c>-Infinity</c>. rosbridge reads those words (its json module does) and
/// refuses <c>null</c> in a float field; System.Text.Json reads the text only with the words
/// rewritten, NaN as <c>null</c>, so only such a frame may have a float's <c>null</c> let through,
/// as the NaN it was. A dispatch is synchronous on the client's read loop, so the frame's flag is
/// the thread's while it runs.
/// </summary>
internal static class NonFiniteFrame
{
    [ThreadStatic]
    private static bool current;

    /// <summary>Whether a <c>null</c> in a float field of the frame under dispatch is a NaN.</summary>
    public static bool NullIsNaN => current;

    /// <summary>Marks the frame under dispatch on this thread until the scope is disposed.</summary>
    public static Scope Enter(bool nonFiniteLiterals)
    {
        bool outer = current;
        current = nonFiniteLiterals;
        return new Scope(outer);
    }

    /// <summary>Puts back the flag of the frame (if any) that was under dispatch before.</summary>
    public readonly struct Scope : IDisposable
    {
        private readonly bool outer;

        internal Scope(bool outer) => this.outer = outer;

        /// <inheritdoc />
        public void Dispose() => current = outer;
    }
}
