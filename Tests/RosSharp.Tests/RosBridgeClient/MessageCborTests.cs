namespace RosSharp.Tests.RosBridgeClient;

using System;
using System.Formats.Cbor;
using System.Reflection;
using System.Text;
using System.Text.Json;
using RosSharp.Bridge.Compression;
using RosSharp.Bridge.Types;
using RosSharp.RosBridgeProtocol.Compression;
using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.Serializers;
using RosSharp.RosBridgeClient.Serializers.Cbor;
using RosSharp.Tests.Support;
using Xunit;

/// <summary>
/// Every message class of both dialects through <c>compression: "cbor"</c>: the bridge's CBOR
/// frame of a sample (byte strings and typed arrays where the bridge knows the type), read by the
/// client straight into the class, must be the sample again, and the same object the JSON route
/// (the frame converted to JSON, then deserialized) makes of it.
/// </summary>
[TestKind(Kind.Unit)]
public class MessageCborTests
{
    [Theory]
    [MemberData(nameof(MessageJsonTests.SerializerAndMessageTypeNames), MemberType = typeof(MessageJsonTests))]
    public void Each_message_type_from_the_bridges_cbor_frame_reads_back_as_the_sample_and_as_the_JSON_route_reads_it(string serializerName, string typeName)
    {
        Type type = MessageJsonTests.TypeNamed(typeName);
        ISerializer serializer = SerializerCases.ByName(serializerName);
        string json = Write(serializer, SampleMessages.Create(type));
        MessageConformer? conformer = TypeRegistry.Standard.Message(Message.GetRosMessageName(type));
        byte[] frame = BridgeFrame(Conformed(json, conformer), conformer);

        CborIncomingMessage envelope = CborIncomingMessage.Read(frame, serializer, ignoreCase: serializer is NewtonsoftSerializer);
        object direct = Deserialize(envelope.GetPayload("msg")!, type);
        object viaJson = Deserialize(serializer.Parse(CborToJson.Convert(frame)).GetPayload("msg")!, type);

        Assert.IsType(type, direct);
        Assert.Equal(json, Write(serializer, direct));
        Assert.Equal(Write(serializer, viaJson), Write(serializer, direct));
        if (conformer is not null)
        {
            // With the type known, every field is in rosbridge's form, and none needs the JSON route.
            Assert.True(TryReadDirectly(type, MsgOf(frame), serializer is NewtonsoftSerializer, out object? alone), $"{typeName} fell back to the JSON route.");
            Assert.Equal(json, Write(serializer, alone!));
        }
    }

    /// <summary>
    /// The message as the bridge passes it on: checked and in definition order. A sample's fixed-size
    /// arrays have the sample's length, not the type's, which the check refuses; such a sample goes
    /// to the encoder as it is, typed by its definition all the same.
    /// </summary>
    private static string Conformed(string json, MessageConformer? conformer)
    {
        try
        {
            return conformer?.Conform(new RawJson(json)).Text ?? json;
        }
        catch (ConformanceException)
        {
            return json;
        }
    }

    /// <summary>The frame the bridge sends a cbor subscriber for a publish of <paramref name="msg"/>.</summary>
    internal static byte[] BridgeFrame(string msg, MessageConformer? conformer)
    {
        using JsonDocument document = JsonDocument.Parse(msg, new JsonDocumentOptions { MaxDepth = 256 });
        return JsonToCbor.Publish("/t", document.RootElement, conformer?.Shapes, msg.Length);
    }

    /// <summary>The bytes of the <c>msg</c> item of a publish frame.</summary>
    internal static ReadOnlyMemory<byte> MsgOf(byte[] frame)
    {
        var reader = new CborReader(frame);
        reader.ReadStartMap();
        while (reader.ReadTextString() != "msg")
        {
            reader.SkipValue();
        }

        int start = frame.Length - reader.BytesRemaining;
        reader.SkipValue();
        return frame.AsMemory(start, frame.Length - reader.BytesRemaining - start);
    }

    internal static bool TryReadDirectly(Type type, ReadOnlyMemory<byte> item, bool ignoreCase, out object? value)
    {
        object?[] arguments = { item, ignoreCase, null };
        bool read = (bool)typeof(CborDecoders).GetMethod(nameof(CborDecoders.TryRead))!.MakeGenericMethod(type).Invoke(null, arguments)!;
        value = arguments[2];
        return read;
    }

    internal static object Deserialize(MessagePayload payload, Type type)
    {
        try
        {
            return typeof(MessagePayload).GetMethod(nameof(MessagePayload.Deserialize))!.MakeGenericMethod(type).Invoke(payload, null)!;
        }
        catch (TargetInvocationException e) when (e.InnerException is not null)
        {
            throw e.InnerException;
        }
    }

    private static string Write(ISerializer serializer, object value) => Encoding.UTF8.GetString(serializer.Serialize(value));
}
