namespace RosSharp.Tests.RosBridgeClient;

using System;
using System.Linq;
using System.Reflection;
using System.Text;
using RosSharp.RosBridgeClient.Protocols;
using WebSocketSharp;
using Xunit;

/// <summary>A websocket-sharp message's bytes are taken as received: not copied, and not decoded into the string websocket-sharp would cache.</summary>
[TestKind(Kind.Unit)]
public class WebSocketSharpMessageTests
{
    private static readonly FieldInfo CachedText = typeof(MessageEventArgs).GetField("_data", BindingFlags.Instance | BindingFlags.NonPublic)!;

    [Fact]
    public void A_text_message_is_read_as_its_bytes_without_making_a_string_of_it()
    {
        byte[] bytes = Encoding.UTF8.GetBytes("{\"op\":\"publish\",\"msg\":{\"data\":\"héllo ✓\"}}");
        MessageEventArgs message = Message(opcode: 1, bytes);

        Assert.True(WebSocketSharpMessage.Direct);
        Assert.Same(bytes, WebSocketSharpMessage.BytesOf(message));
        Assert.Null(CachedText.GetValue(message));

        // What the library's own getter does, which this avoids.
        Assert.Same(bytes, message.RawData);
        Assert.Equal("{\"op\":\"publish\",\"msg\":{\"data\":\"héllo ✓\"}}", CachedText.GetValue(message));
    }

    [Fact]
    public void A_binary_message_is_read_as_its_bytes()
    {
        byte[] bytes = { 0xA1, 0x62, 0x6F, 0x70, 0x61, 0x78 };

        Assert.Same(bytes, WebSocketSharpMessage.BytesOf(Message(opcode: 2, bytes)));
    }

    /// <summary>A message as websocket-sharp 1.0.1 makes one (its constructor is internal): opcode 1 text, 2 binary.</summary>
    private static MessageEventArgs Message(int opcode, byte[] bytes)
    {
        Type opcodes = typeof(MessageEventArgs).Assembly.GetType("WebSocketSharp.Opcode")!;
        ConstructorInfo constructor = typeof(MessageEventArgs).GetConstructors(BindingFlags.Instance | BindingFlags.NonPublic).Single(c => c.GetParameters().Length == 2);
        return (MessageEventArgs)constructor.Invoke(new object[] { Enum.ToObject(opcodes, opcode), bytes });
    }
}
