namespace RosSharp.Tests.RosBridgeClient;

using System;
using System.Collections.Concurrent;
using System.Collections.Generic;
using System.Globalization;
using System.Linq;
using System.Text;
using System.Text.Json;
using System.Threading.Tasks;
using RosSharp.RosBridgeProtocol.Fragments;
using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.Internal;
using RosSharp.Tests.Support;
using Xunit;
using Xunit.Abstractions;
using M = RosSharp.RosBridgeClient.MessageTypes;

/// <summary>
/// <c>fragment</c>s between RosSocket and a raw server, in exactly the shapes rosbridge_library's
/// fragmentation.py and defragmentation.py give and take.
/// </summary>
[TestKind(Kind.Integration)]
public class RealBridgeFragmentTests : LoopbackSocketTest
{
    private const string Robot = "🤖";

    public RealBridgeFragmentTests(ITestOutputHelper output)
        : base(output)
    {
    }

    [Theory]
    [MemberData(nameof(TestTransports.WithSerializers), MemberType = typeof(TestTransports))]
    public async Task Publishes_fragmented_as_rosbridge_does_reach_the_subscription_whole(string transport, string serializer)
    {
        await using LoopbackSession session = await StartAsync(transport, serializer);
        (LoopbackBridge bridge, RosSocket socket) = session;
        string topic = UniqueName.For("/fragmented");
        var received = new ConcurrentQueue<string>();
        socket.Subscribe<M.Std.String>(topic, message => received.Enqueue(message.data));
        await bridge.WaitForOpAsync("subscribe");
        string first = string.Concat(Enumerable.Repeat("héllo \"wörld\" ✓ 🤖 ", 250));
        string second = new('x', 5000);

        // Each publish has no id, so each series is named 0, one after the other; total is a fraction.
        foreach (string fragment in PythonFragments(PythonPublish(topic, first), 100, "0").Concat(PythonFragments(PythonPublish(topic, second), 100, "0")))
        {
            await bridge.SendAsync(fragment);
        }

        await Poll.UntilAsync(() => received.Count == 2, "both fragmented publishes");
        Assert.Equal(new[] { first, second }, received.ToArray());
    }

    [Theory]
    [MemberData(nameof(SerializerCases.Names), MemberType = typeof(SerializerCases))]
    public async Task A_fragmented_publish_read_after_later_fragmented_ones_were_joined_is_still_itself(string serializer)
    {
        // The series are joined in pooled buffers: one a subscription has not read yet must not be
        // reused for the next series.
        await using LoopbackSession session = await StartAsync("net", serializer);
        (LoopbackBridge bridge, RosSocket socket) = session;
        string topic = UniqueName.For("/fragmented_held");
        var received = new ConcurrentQueue<string>();
        var release = new TaskCompletionSource(TaskCreationOptions.RunContinuationsAsynchronously);
        socket.Subscribe<M.Std.String>(topic, message =>
        {
            if (message.data == "hold")
            {
                release.Task.Wait(Bound);
            }

            received.Enqueue(message.data);
        });
        await bridge.WaitForOpAsync("subscribe");
        string[] texts = { new('a', 5000), new('b', 5000), new('c', 5000), new('d', 5000) };

        await bridge.SendAsync(PythonPublish(topic, "hold"));
        foreach (string text in texts)
        {
            foreach (string fragment in PythonFragments(PythonPublish(topic, text), 700, "0"))
            {
                await bridge.SendAsync(fragment);
            }
        }

        // A marker behind them all: once it is routed, every series has been joined and parsed.
        string marker = UniqueName.For("/marker");
        var routed = new TaskCompletionSource(TaskCreationOptions.RunContinuationsAsynchronously);
        socket.Subscribe<M.Std.String>(marker, _ => routed.TrySetResult());
        await bridge.WaitForOpAsync("subscribe", m => m.GetProperty("topic").GetString() == marker);
        await bridge.SendAsync(PythonPublish(marker, "m"));
        await routed.Task.WaitAsync(Bound);
        release.TrySetResult();

        await Poll.UntilAsync(() => received.Count == 5, "the held publish and the four fragmented ones");
        Assert.Equal(new[] { "hold" }.Concat(texts), received.ToArray());
    }

    [Theory]
    [MemberData(nameof(SerializerCases.Names), MemberType = typeof(SerializerCases))]
    public async Task Interleaved_series_with_integer_and_string_ids_and_whole_totals_are_assembled_apart(string serializer)
    {
        await using LoopbackSession session = await StartAsync("net", serializer);
        (LoopbackBridge bridge, RosSocket socket) = session;
        string topic = UniqueName.For("/interleaved");
        var received = new ConcurrentQueue<string>();
        socket.Subscribe<M.Std.String>(topic, message => received.Enqueue(message.data));
        await bridge.WaitForOpAsync("subscribe");
        // 301 characters in slices of 100: total is exactly 4.0, as Python writes it.
        string textA = new('a', 301 - PythonPublish(topic, "").Length);
        string a = PythonPublish(topic, textA);
        string b = PythonPublish(topic, new string('b', 777));
        string[] seriesA = PythonFragments(a, 100, "0").ToArray();
        string[] seriesB = PythonFragments(b, 100, "\"publish:/b:7\"").ToArray();
        Assert.Contains("\"total\": 4.0", seriesA[0], StringComparison.Ordinal);

        for (int i = 0; i < Math.Max(seriesA.Length, seriesB.Length); i++)
        {
            if (i < seriesB.Length)
            {
                await bridge.SendAsync(seriesB[i]);
            }

            if (i < seriesA.Length)
            {
                await bridge.SendAsync(seriesA[i]);
            }
        }

        await Poll.UntilAsync(() => received.Count == 2, "both interleaved publishes");
        Assert.Equal(new[] { textA, new string('b', 777) }, received.OrderBy(x => x, StringComparer.Ordinal));
    }

    [Theory]
    [MemberData(nameof(SerializerCases.Names), MemberType = typeof(SerializerCases))]
    public async Task Fragments_with_unusable_numbers_or_ids_are_skipped_with_a_clear_log_line(string serializer)
    {
        var lines = new ConcurrentQueue<string>();
        await using LoopbackBridge bridge = await LoopbackBridge.StartAsync();
        await using RosSocket socket = await TestTransports.ConnectAsync("net", serializer, bridge.Uri, Output, options => options with
        {
            // Every line, for their wording; RepeatedWarningTests check that repeats are counted.
            RepeatedWarningInterval = TimeSpan.Zero,
            Log = line =>
            {
                lines.Enqueue(line);
                Output.WriteLine(line);
            },
        });
        string topic = UniqueName.For("/unusable");
        var received = new ConcurrentQueue<string>();
        socket.Subscribe<M.Std.String>(topic, message => received.Enqueue(message.data));
        await bridge.WaitForOpAsync("subscribe");
        string whole = PythonPublish(topic, "never");
        string[] junk =
        {
            Fragment("\"n\"", whole, "1.5", "2"),
            Fragment("\"t\"", whole, "0", "-2.0"),
            Fragment("\"h\"", whole, "0", "0.5"),
            Fragment("true", whole, "0", "1"),
            Fragment("1.5", whole, "0", "1"),
        };

        foreach (string text in junk)
        {
            await bridge.SendAsync(text);
        }

        await bridge.SendAsync(PythonFragments(PythonPublish(topic, "good"), 1000, "0").Single());
        await Poll.UntilAsync(() => received.Contains("good"), "the good message after the junk");

        Assert.Equal(new[] { "good" }, received.ToArray());
        Assert.Contains(lines, l => l.Contains("fragment 'n' has num 1.5; it must be a whole number from 0", StringComparison.Ordinal));
        Assert.Contains(lines, l => l.Contains("fragment 't' has total -2; it must be a number of at least 1", StringComparison.Ordinal));
        Assert.Contains(lines, l => l.Contains("fragment 'h' has total 0.5", StringComparison.Ordinal));
        Assert.Equal(2, lines.Count(l => l.Contains("a fragment needs a string or integer 'id'", StringComparison.Ordinal)));
    }

    [Theory]
    [MemberData(nameof(SerializerCases.Names), MemberType = typeof(SerializerCases))]
    public async Task A_series_over_the_size_bound_is_dropped_and_later_series_still_work(string serializer)
    {
        await using LoopbackBridge bridge = await LoopbackBridge.StartAsync();
        await using RosSocket socket = await TestTransports.ConnectAsync("net", serializer, bridge.Uri, Output, options => options with { MaxMessageSize = 1000 });
        string topic = UniqueName.For("/bounded");
        var received = new ConcurrentQueue<string>();
        socket.Subscribe<M.Std.String>(topic, message => received.Enqueue(message.data));
        await bridge.WaitForOpAsync("subscribe");

        foreach (string fragment in PythonFragments(PythonPublish(topic, new string('x', 1500)), 100, "0"))
        {
            await bridge.SendAsync(fragment);
        }

        foreach (string fragment in PythonFragments(PythonPublish(topic, new string('y', 800)), 100, "0"))
        {
            await bridge.SendAsync(fragment);
        }

        await Poll.UntilAsync(() => !received.IsEmpty, "the message within the bound");
        Assert.Equal(new[] { new string('y', 800) }, received.ToArray());
    }

    [Theory]
    [MemberData(nameof(TestTransports.WithSerializers), MemberType = typeof(TestTransports))]
    public async Task A_message_over_FragmentSize_goes_out_as_fragments_defragmentation_py_can_join(string transport, string serializer)
    {
        await using LoopbackBridge bridge = await LoopbackBridge.StartAsync();
        await using RosSocket socket = await TestTransports.ConnectAsync(transport, serializer, bridge.Uri, Output, options => options with { FragmentSize = 200 });
        string topic = UniqueName.For("/outgoing");
        string advertisement = socket.Advertise<M.Std.String>(topic);
        string text = string.Concat(Enumerable.Repeat("héllo \"wörld\" ✓ 🤖 ", 20));

        await socket.PublishAsync(advertisement, new M.Std.String { data = text }).AsTask().WaitAsync(Bound);
        await socket.PublishAsync(advertisement, new M.Std.String { data = text }).AsTask().WaitAsync(Bound);
        await socket.PublishAsync(advertisement, new M.Std.String { data = "short" }).AsTask().WaitAsync(Bound);
        await bridge.WaitForOpAsync("publish", p => p.GetProperty("msg").GetProperty("data").GetString() == "short");

        List<IGrouping<string, JsonElement>> series = bridge.ReceivedOps("fragment").GroupBy(f => f.GetProperty("id").GetString()!).ToList();
        Assert.Equal(2, series.Count);
        Assert.All(series, one => Assert.True(one.Count() >= 3));
        foreach (IGrouping<string, JsonElement> one in series)
        {
            JsonElement[] fragments = one.ToArray();
            // defragmentation.py wants an integer total (it ranges over it), nums from 0, and joins in arrival order.
            Assert.All(fragments, f => Assert.Equal(JsonValueKind.Number, f.GetProperty("total").ValueKind));
            Assert.All(fragments, f => Assert.Equal(fragments.Length.ToString(CultureInfo.InvariantCulture), f.GetProperty("total").GetRawText()));
            Assert.Equal(Enumerable.Range(0, fragments.Length), fragments.Select(f => f.GetProperty("num").GetInt32()));
            Assert.All(fragments, f => Assert.InRange(f.GetProperty("data").GetString()!.Length, 1, 201));
            using JsonDocument whole = JsonDocument.Parse(string.Concat(fragments.Select(f => f.GetProperty("data").GetString())));
            Assert.Equal("publish", whole.RootElement.GetProperty("op").GetString());
            Assert.Equal(text, whole.RootElement.GetProperty("msg").GetProperty("data").GetString());
        }

        Assert.Single(bridge.ReceivedOps("publish"));
    }

    [Theory]
    [MemberData(nameof(SerializerCases.Names), MemberType = typeof(SerializerCases))]
    public async Task Boundaries_inside_the_escapes_of_non_ASCII_characters_join_to_the_text_sent(string serializer)
    {
        (LoopbackSession session, string topic, ConcurrentQueue<string> received) = await SubscribedAsync(serializer, "/escaped");
        await using LoopbackSession _ = session;
        LoopbackBridge bridge = session.Bridge;
        // Python's text holds "\ud83e\udd16" for the robot and "\u00e9" for é: slices of 1 to 13 characters
        // cut inside each escape, and between the two halves of the pair, at every place.
        const string Text = "é🤖✓ \"q\" 🤖é";
        string whole = PythonPublish(topic, Text);
        Assert.Contains("\\ud83e\\udd16", whole, StringComparison.OrdinalIgnoreCase);

        for (int size = 1; size <= 13; size++)
        {
            foreach (string fragment in PythonFragments(whole, size, "0"))
            {
                await bridge.SendAsync(fragment);
            }
        }

        await Poll.UntilAsync(() => received.Count == 13, "one message per slice size");
        Assert.All(received, text => Assert.Equal(Text, text));
    }

    [Theory]
    [MemberData(nameof(SerializerCases.Names), MemberType = typeof(SerializerCases))]
    public async Task Slices_of_unescaped_non_ASCII_text_join_byte_for_byte(string serializer)
    {
        (LoopbackSession session, string topic, ConcurrentQueue<string> received) = await SubscribedAsync(serializer, "/unescaped");
        await using LoopbackSession _ = session;
        LoopbackBridge bridge = session.Bridge;
        string text = string.Concat(Enumerable.Repeat("héllo wörld ✓ " + Robot + " ", 40));
        // A sender that writes UTF-8 as it is (this project's bridge): slices of 7 characters
        // end between characters of one, two, three and four bytes, never inside one. Written by
        // hand: the loopback's JSON would escape the characters outside the BMP.
        string whole = $"{{\"op\":\"publish\",\"topic\":\"{topic}\",\"msg\":{{\"data\":\"{text}\"}}}}";
        List<string> slices = FragmentSlicer.Slice(whole, 7);
        Assert.Contains(slices, s => s.EndsWith(Robot, StringComparison.Ordinal));

        for (int num = 0; num < slices.Count; num++)
        {
            await bridge.SendAsync($"{{\"op\":\"fragment\",\"id\":\"raw\",\"data\":\"{slices[num].Replace("\\", "\\\\", StringComparison.Ordinal).Replace("\"", "\\\"", StringComparison.Ordinal)}\",\"num\":{num},\"total\":{slices.Count}}}");
        }

        await Poll.UntilAsync(() => !received.IsEmpty, "the joined message");
        Assert.Equal(text, received.Single());
    }

    [Theory]
    [MemberData(nameof(SerializerCases.Names), MemberType = typeof(SerializerCases))]
    public async Task A_large_message_in_fragments_as_rosbridge_sends_it_arrives_whole(string serializer)
    {
        (LoopbackSession session, string topic, ConcurrentQueue<string> received) = await SubscribedAsync(serializer, "/large");
        await using LoopbackSession _ = session;
        LoopbackBridge bridge = session.Bridge;
        var text = new StringBuilder();
        for (int i = 0; text.Length < 2_000_000; i++)
        {
            text.Append(i).Append(i % 3 == 0 ? " ✓ 🤖 " : " é \"quoted\" ");
        }

        string[] fragments = PythonFragments(PythonPublish(topic, text.ToString()), 100_000, "0").ToArray();
        Assert.True(fragments.Length > 20, $"{fragments.Length} fragments");
        foreach (string fragment in fragments)
        {
            await bridge.SendAsync(fragment);
        }

        await Poll.UntilAsync(() => !received.IsEmpty, "the large message");
        Assert.Equal(text.ToString(), received.Single());
    }

    [Theory]
    [MemberData(nameof(SerializerCases.Names), MemberType = typeof(SerializerCases))]
    public async Task A_pair_cut_between_its_halves_arrives_as_replacement_characters_and_the_connection_goes_on(string serializer)
    {
        (LoopbackSession session, string topic, ConcurrentQueue<string> received) = await SubscribedAsync(serializer, "/halves");
        await using LoopbackSession _ = session;
        LoopbackBridge bridge = session.Bridge;
        string text = "before " + Robot + " after";
        // By hand: the loopback's JSON escapes characters outside the BMP, and this one must stay a pair.
        string whole = $"{{\"op\":\"publish\",\"topic\":\"{topic}\",\"msg\":{{\"data\":\"{text}\"}}}}";
        int cut = whole.IndexOf(Robot, StringComparison.Ordinal) + 1;
        // Unlike rosbridge's Python, which cuts between code points: each slice holds a lone surrogate's escape.
        string[] slices = { Escaped(whole[..cut]), Escaped(whole[cut..]) };
        Assert.EndsWith("\\ud83e\"", slices[0], StringComparison.Ordinal);

        // Newtonsoft.Json reads each lone escape as U+FFFD, and so the slices always joined; System.Text.Json
        // refuses to read it as text, which used to end the connection from the receive loop.
        await bridge.SendAsync($"{{\"op\":\"fragment\",\"id\":\"halves\",\"data\":{slices[1]},\"num\":1,\"total\":2}}");
        await bridge.SendAsync($"{{\"op\":\"fragment\",\"id\":\"halves\",\"data\":{slices[0]},\"num\":0,\"total\":2}}");
        await bridge.SendAsync(LoopbackBridge.ToJson(new { op = "publish", topic, msg = new { data = "next" } }));

        await Poll.UntilAsync(() => received.Count == 2, "the joined message and the next");
        Assert.Equal(new[] { "before \uFFFD\uFFFD after", "next" }, received.ToArray());
        Assert.Single(bridge.Connections);
    }

    /// <summary>A session whose socket has subscribed (the bridge saw it) to a new topic of <paramref name="prefix"/>, keeping what arrives.</summary>
    private async Task<(LoopbackSession Session, string Topic, ConcurrentQueue<string> Received)> SubscribedAsync(string serializer, string prefix)
    {
        LoopbackSession session = await StartAsync("net", serializer);
        try
        {
            string topic = UniqueName.For(prefix);
            var received = new ConcurrentQueue<string>();
            session.Socket.Subscribe<M.Std.String>(topic, message => received.Enqueue(message.data));
            await session.Bridge.WaitForOpAsync("subscribe");
            return (session, topic, received);
        }
        catch
        {
            await session.DisposeAsync();
            throw;
        }
    }

    /// <summary>A JSON string of <paramref name="text"/> as Python's ensure_ascii writes one, a lone surrogate as its escape (System.Text.Json would write U+FFFD).</summary>
    private static string Escaped(string text)
    {
        var json = new StringBuilder("\"");
        foreach (char c in text)
        {
            json.Append(c switch
            {
                '"' => "\\\"",
                '\\' => "\\\\",
                < ' ' or > '~' => $"\\u{(int)c:x4}",
                _ => c.ToString(),
            });
        }

        return json.Append('"').ToString();
    }
    /// <summary>A publish as rosbridge's Python writes it: <c>json.dumps</c> spacing, non-ASCII escaped.</summary>
    private static string PythonPublish(string topic, string data) =>
        $"{{\"op\": \"publish\", \"topic\": {Ascii(topic)}, \"msg\": {{\"data\": {Ascii(data)}}}}}";

    /// <summary>fragmentation.py's series for <paramref name="whole"/>: <c>total = (len - 1) / size + 1</c> in Python 3, a float.</summary>
    private static IEnumerable<string> PythonFragments(string whole, int size, string id)
    {
        string total = (((whole.Length - 1) / (double)size) + 1).ToString("R", CultureInfo.InvariantCulture);
        total = total.Contains('.', StringComparison.Ordinal) ? total : total + ".0";
        for (int start = 0, num = 0; start < whole.Length; start += size, num++)
        {
            yield return $"{{\"op\": \"fragment\", \"id\": {id}, \"data\": {Ascii(whole.Substring(start, Math.Min(size, whole.Length - start)))}, \"num\": {num}, \"total\": {total}}}";
        }
    }

    private static string Fragment(string id, string data, string num, string total) =>
        $"{{\"op\": \"fragment\", \"id\": {id}, \"data\": {Ascii(data)}, \"num\": {num}, \"total\": {total}}}";

    // The default encoder escapes everything outside ASCII, as Python's ensure_ascii does.
    private static string Ascii(string value) => JsonSerializer.Serialize(value);
}
