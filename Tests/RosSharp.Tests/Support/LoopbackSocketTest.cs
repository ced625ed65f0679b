namespace RosSharp.Tests.Support;

using System;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient;
using Xunit.Abstractions;

/// <summary>What every test of a socket against a <see cref="LoopbackBridge"/> shares: its output, its time bound, a session.</summary>
public abstract class LoopbackSocketTest
{
    /// <summary>The bound on any single wait in a test; a passing test takes a small part of it.</summary>
    protected static readonly TimeSpan Bound = TimeSpan.FromSeconds(10);

    /// <summary>Keeps the test's output, where the sockets' log lines go.</summary>
    protected LoopbackSocketTest(ITestOutputHelper output)
    {
        Output = output;
    }

    /// <summary>The test's output.</summary>
    protected ITestOutputHelper Output { get; }

    /// <summary>A socket's log that keeps each line in <paramref name="lines"/> and writes it to the test's output.</summary>
    protected Log RecordTo(System.Collections.Concurrent.ConcurrentQueue<string> lines) => line =>
    {
        lines.Enqueue(line);
        Output.WriteLine(line);
    };

    /// <summary>A bridge and a socket on <paramref name="transport"/> with <paramref name="serializer"/> (and options <paramref name="adjust"/> changes), connected.</summary>
    protected Task<LoopbackSession> StartAsync(string transport, string serializer = "microsoft", Func<RosSocketOptions, RosSocketOptions>? adjust = null) =>
        LoopbackSession.StartAsync(transport, serializer, Output, adjust);
}
