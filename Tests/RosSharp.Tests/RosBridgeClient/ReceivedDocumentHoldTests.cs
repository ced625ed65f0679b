namespace RosSharp.Tests.RosBridgeClient;

using System;
using System.Collections.Concurrent;
using System.Linq;
using System.Text;
using System.Text.Json;
using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.Internal;
using RosSharp.RosBridgeClient.Serializers;
using Xunit;
using M = RosSharp.RosBridgeClient.MessageTypes;

/// <summary>
/// The parsed document of a received frame is given back once the frame is handled, unless a
/// reader holds it, and only after every hold is released; what a payload was read into outlives it.
/// </summary>
[TestKind(Kind.Unit)]
public class ReceivedDocumentHoldTests
{
    [Fact]
    public void A_frames_document_is_given_back_when_handled_unless_a_reader_holds_it()
    {
        var topics = new TopicRegistry();
        MessagePayload? unheld = null;
        var held = new ConcurrentQueue<MessagePayload>();
        topics.AddSubscriber(new TopicSubscriber("s1", "/unheld", raw: false, payload => unheld = payload));
        topics.AddSubscriber(new TopicSubscriber("s2", "/held", raw: false, payload =>
        {
            payload.Retain();
            held.Enqueue(payload);
        }));
        IncomingOperations incoming = Create(topics);

        incoming.ReceiveFrame(Publish("/unheld", "gone"));
        for (int i = 0; i < 3; i++)
        {
            incoming.ReceiveFrame(Publish("/held", "kept " + i));
        }

        incoming.ReceiveFrame(Publish("/unheld", "gone again"));

        // Handled and held by nobody: its document was disposed, its pooled memory returned.
        Assert.Throws<ObjectDisposedException>(() => unheld!.Kind);
        Assert.Equal(new[] { "kept 0", "kept 1", "kept 2" }, held.Select(p => p.Deserialize<M.Std.String>().data).ToArray());
        MessagePayload first = held.First();
        first.Release();
        Assert.Throws<ObjectDisposedException>(() => first.Kind);
        Assert.Equal("kept 1", held.ElementAt(1).Deserialize<M.Std.String>().data);
    }

    [Fact]
    public void A_frame_held_twice_is_given_back_only_after_both_holds()
    {
        var topics = new TopicRegistry();
        var held = new ConcurrentQueue<MessagePayload>();
        foreach (string id in new[] { "a", "b" })
        {
            topics.AddSubscriber(new TopicSubscriber(id, "/twice", raw: false, payload =>
            {
                payload.Retain();
                held.Enqueue(payload);
            }));
        }

        IncomingOperations incoming = Create(topics);
        incoming.ReceiveFrame(Publish("/twice", "shared"));
        MessagePayload[] both = held.ToArray();

        both[0].Release();
        Assert.Equal("shared", both[1].Deserialize<M.Std.String>().data);
        both[1].Release();
        Assert.Throws<ObjectDisposedException>(() => both[1].Kind);
    }

    [Fact]
    public void What_a_payload_is_read_into_outlives_the_document_raw_json_too()
    {
        var topics = new TopicRegistry();
        MessagePayload? kept = null;
        topics.AddSubscriber(new TopicSubscriber("s", "/raw", raw: false, payload =>
        {
            payload.Retain();
            kept = payload;
        }));
        IncomingOperations incoming = Create(topics);
        incoming.ReceiveFrame(Encoding.UTF8.GetBytes("{\"op\":\"publish\",\"topic\":\"/raw\",\"msg\":{\"inner\":{\"a\":[1,\"ü\"]},\"data\":\"x\"}}"));

        WithRawJson read = kept!.Deserialize<WithRawJson>();
        kept.Release();

        Assert.Throws<ObjectDisposedException>(() => kept.Kind);
        Assert.Equal("{\"a\":[1,\"ü\"]}", read.inner!.Text);
        Assert.Equal("x", read.data);
    }


    private static byte[] Publish(string topic, string data) => JsonSerializer.SerializeToUtf8Bytes(new { op = "publish", topic, msg = new { data } });

    private static IncomingOperations Create(TopicRegistry topics) => new(
        new RosSocketOptions(),
        MicrosoftSerializer.Instance,
        new LogSink(null, null),
        new Uri("ws://127.0.0.1:9/"),
        topics,
        new Registry<PendingCall>(),
        new Registry<ServiceProvider>(),
        new Registry<SentGoal>(),
        new Registry<ActionProvider>(),
        _ => { });

    /// <summary>A message class with a field the serializers keep as raw JSON text.</summary>
    public sealed class WithRawJson : Message
    {
        public RawJson? inner { get; set; }

        public string data { get; set; } = "";
    }
}
