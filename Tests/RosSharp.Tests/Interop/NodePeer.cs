namespace RosSharp.Tests.Interop;

using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Text.Json;
using System.Threading;
using System.Threading.Tasks;
using Xunit;

/// <summary>
/// One roslibjs peer: a script of Tests/Interop run as <c>node script --url … …</c>, whose
/// events (one JSON object a line, with an <c>event</c> field) a test reads in order.
/// Disposing it kills the process if it is still running.
/// </summary>
internal sealed class NodePeer : IAsyncDisposable
{
    /// <summary>How long a test waits for one event, or for the peer to exit.</summary>
    public static readonly TimeSpan Limit = TimeSpan.FromSeconds(40);

    // Shorter than a test's wait, so a stuck peer reports itself ("gave up after …") first.
    private static readonly TimeSpan PeerDeadline = TimeSpan.FromSeconds(30);

    private readonly ChildProcess process;
    private readonly string script;
    private readonly List<JsonElement> events = new();

    private NodePeer(ChildProcess process, string script)
    {
        this.process = process;
        this.script = script;
    }

    /// <summary>Every event read so far, in order.</summary>
    public IReadOnlyList<JsonElement> Events => events;

    /// <summary>Starts <paramref name="script"/> against the bridge at <paramref name="bridge"/>.</summary>
    public static async Task<NodePeer> StartAsync(string script, Uri bridge, params string[] arguments)
    {
        string node = await NodeRuntime.RequireAsync();
        var commandLine = new List<string>
        {
            Path.Combine(NodeRuntime.InteropDirectory, script),
            "--url", bridge.ToString(),
            "--timeout-ms", ((int)PeerDeadline.TotalMilliseconds).ToString(System.Globalization.CultureInfo.InvariantCulture),
        };
        commandLine.AddRange(arguments);
        return new NodePeer(ChildProcess.Start(node, commandLine, NodeRuntime.InteropDirectory), script);
    }

    /// <summary>Reads events up to the next <paramref name="name"/> event and returns it; the ones before it stay in <see cref="Events"/>.</summary>
    public async Task<JsonElement> NextAsync(string name) => (await ReadThroughAsync(name))[^1];

    /// <summary>Reads events up to and including the next <paramref name="name"/> event and returns them all.</summary>
    public async Task<List<JsonElement>> ReadThroughAsync(string name)
    {
        var read = new List<JsonElement>();
        using var cts = new CancellationTokenSource(Limit);
        while (true)
        {
            string? line;
            try
            {
                line = await process.ReadLineAsync(cts.Token);
            }
            catch (OperationCanceledException)
            {
                throw Failure($"no '{name}' event within {Limit.TotalSeconds:0} s");
            }

            if (line is null)
            {
                int exit = await process.WaitForExitAsync(Limit);
                throw Failure($"it exited ({exit}) before a '{name}' event");
            }

            JsonElement element;
            try
            {
                using JsonDocument document = JsonDocument.Parse(line);
                element = document.RootElement.Clone();
            }
            catch (JsonException)
            {
                throw Failure($"it printed a line that is not JSON: {line}");
            }

            events.Add(element);
            read.Add(element);
            if (element.TryGetProperty("event", out JsonElement kind) && kind.GetString() == name)
            {
                return read;
            }
        }
    }

    /// <summary>Reads events up to the next <paramref name="name"/> event, then expects the peer to exit cleanly after it; returns the event.</summary>
    public async Task<JsonElement> EndsWithAsync(string name)
    {
        JsonElement last = await NextAsync(name);
        await ExitsCleanlyAsync();
        return last;
    }

    /// <summary>Waits for the peer to end by itself, and fails unless it exited 0 with no more events.</summary>
    public async Task ExitsCleanlyAsync()
    {
        using var cts = new CancellationTokenSource(Limit);
        var extra = new List<string>();
        try
        {
            while (await process.ReadLineAsync(cts.Token) is { } line)
            {
                extra.Add(line);
            }
        }
        catch (OperationCanceledException)
        {
            throw Failure($"it was still running {Limit.TotalSeconds:0} s after its last awaited event");
        }

        int exit = await process.WaitForExitAsync(Limit);
        Assert.True(exit == 0 && extra.Count == 0, Describe($"it exited {exit}" + (extra.Count == 0 ? "" : " after more events: " + string.Join(" ", extra))));
    }

    public ValueTask DisposeAsync() => process.DisposeAsync();

    private Exception Failure(string what) => new InvalidOperationException(Describe(what));

    private string Describe(string what) =>
        $"roslibjs peer {script}: {what}.{Environment.NewLine}Events: {string.Join(" ", events.Select(e => e.GetRawText()))}{Environment.NewLine}Its errors: {process.Error}";
}
