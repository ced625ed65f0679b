namespace RosSharp.RosBridgeClient;

using System;

/// <summary>
/// How a <see cref="RosSocket"/> notices a server that has gone silent without closing the
/// connection. Immutable; derive variants with <c>with</c>. Every frame received counts as life.
/// After <see cref="Interval"/> without one the socket sends a probe (a call to a service nobody
/// offers, which rosbridge refuses at once); if <see cref="Timeout"/> more passes without any frame,
/// the connection is lost, as if it had broken: <see cref="RosSocket.ConnectionLost"/> and
/// reconnecting, or closing, as <see cref="RosSocketOptions.Reconnect"/> says.
/// </summary>
/// <remarks>
/// rosbridge handles one client's calls in order on one thread unless its
/// <c>call_services_in_new_thread</c> is set, and a <c>services_glob</c> that leaves out
/// <c>/rossharp/*</c> makes it ignore the probe; with such a bridge, an idle connection that waits
/// on a service call longer than <see cref="Interval"/> plus <see cref="Timeout"/> would be taken
/// for lost. Lengthen them, or turn the probe off with <see cref="Off"/>.
/// </remarks>
public sealed record KeepAliveOptions
{
    /// <summary>On: a probe after 15 s of silence, lost after 20 s more.</summary>
    public static KeepAliveOptions Default { get; } = new();

    /// <summary>Off: a silent server leaves the socket connected; only per-call timeouts fire.</summary>
    public static KeepAliveOptions Off { get; } = new() { Enabled = false };

    /// <summary>Whether the socket probes a silent server and declares the connection lost.</summary>
    public bool Enabled { get; init; } = true;

    /// <summary>How long the server may send nothing before the socket probes it.</summary>
    public TimeSpan Interval { get; init; } = TimeSpan.FromSeconds(15);

    /// <summary>How long after the probe, still without any frame, the connection is declared lost.</summary>
    public TimeSpan Timeout { get; init; } = TimeSpan.FromSeconds(20);
}
