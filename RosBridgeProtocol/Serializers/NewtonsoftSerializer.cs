namespace RosSharp.RosBridgeClient.Serializers;

using System;
using System.IO;
using System.Runtime.InteropServices;
using System.Text;
using Newtonsoft.Json;
using Newtonsoft.Json.Linq;
using RosSharp.RosBridgeProtocol.Buffers;
using RosSharp.RosBridgeClient.Serializers.NewtonsoftJson;

/// <summary>The serializer on Newtonsoft.Json, for code bases that already use it.</summary>
public sealed class NewtonsoftSerializer : ISerializer
{
    // Strict, as System.Text.Json is: text that is not UTF-8 is an error, not a silent U+FFFD.
    private static readonly UTF8Encoding Utf8 = new(encoderShouldEmitUTF8Identifier: false, throwOnInvalidBytes: true);

    /// <summary>Writes: unset (null) fields are left out, as rosbridge expects of optional fields.</summary>
    internal static readonly JsonSerializer Writer = Create(NullValueHandling.Ignore, nonFiniteAsNull: false);

    /// <summary>
    /// Reads: a null is read, not skipped, so that it becomes NaN in a float and is refused in an
    /// int, as System.Text.Json does (Newtonsoft's Ignore also skips nulls when reading).
    /// </summary>
    internal static readonly JsonSerializer Reader = Create(NullValueHandling.Include, nonFiniteAsNull: false);

    // For a strict-JSON peer: writes NaN and the infinities as null.
    private static readonly JsonSerializer NullWriter = Create(NullValueHandling.Ignore, nonFiniteAsNull: true);

    /// <summary>One shared instance; the serializer holds no per-call state.</summary>
    public static NewtonsoftSerializer Instance { get; } = new();

    /// <summary>A serializer that writes NaN and the infinities as <c>NaN</c>, <c>Infinity</c> and <c>-Infinity</c>, as <see cref="Instance"/> does.</summary>
    public NewtonsoftSerializer()
    {
    }

    /// <summary>A serializer that writes NaN and the infinities as <paramref name="nonFiniteAsNull"/> says.</summary>
    /// <param name="nonFiniteAsNull">
    /// <c>true</c> to write them as <c>null</c>, for a peer that reads strict JSON only; rosbridge
    /// refuses a message with <c>null</c> in a float field, so a bridge then never gets it.
    /// <c>false</c> (the default) to write the bare words Python's json (and so rosbridge) reads.
    /// </param>
    public NewtonsoftSerializer(bool nonFiniteAsNull) => NonFiniteAsNull = nonFiniteAsNull;

    /// <summary>Whether NaN and the infinities are written as <c>null</c> rather than as <c>NaN</c>, <c>Infinity</c> and <c>-Infinity</c>.</summary>
    public bool NonFiniteAsNull { get; }

    /// <inheritdoc />
    public string Name => "newtonsoft";

    /// <inheritdoc />
    public byte[] Serialize<T>(T value)
    {
        using var stream = new MemoryStream();
        using (var writer = new StreamWriter(stream, Utf8, 4096, leaveOpen: true))
        using (var json = new JsonTextWriter(writer))
        {
            (NonFiniteAsNull ? NullWriter : Writer).Serialize(json, value);
        }

        return stream.ToArray();
    }

    /// <summary>
    /// Serializes <paramref name="value"/> as <see cref="Serialize{T}"/> does, byte for byte, encoded
    /// as it is written into an array rented from the shared pool; the caller returns it there once done with it.
    /// NaN and the infinities go out as <c>null</c> when <paramref name="nonFiniteAsNull"/>.
    /// </summary>
    internal static (byte[] Buffer, int Length) SerializePooled(object value, bool nonFiniteAsNull = false)
    {
        // Small to start: the outgoing queue counts the whole rented array against its bound.
        var output = new PooledBufferWriter(512);
        try
        {
            using (var text = new Utf8BufferTextWriter(output))
            using (var json = new Utf8BufferJsonWriter(text))
            {
                (nonFiniteAsNull ? NullWriter : Writer).Serialize(json, value);
            }

            return output.Detach();
        }
        finally
        {
            output.Release();
        }
    }

    /// <inheritdoc />
    public IncomingMessage Parse(ReadOnlyMemory<byte> utf8Json)
    {
        // Strict JSON, nearly every envelope: its objects and arrays stay bytes until a consumer
        // reads one into its type. Anything else is read as it always was, into a token tree.
        if (Utf8Text.IsValid(utf8Json.Span) && EnvelopeScan.TryRead(utf8Json) is { } fields)
        {
            return new NewtonsoftIncomingMessage(fields, utf8Json);
        }

        JToken token;
        try
        {
            using JsonTextReader reader = CreateReader(utf8Json);
            token = JToken.ReadFrom(reader);
            if (reader.Read())
            {
                throw new JsonReaderException("Text follows the end of the JSON value.");
            }
        }
        catch (DecoderFallbackException e)
        {
            // Worded as MicrosoftSerializer words it: the bytes are at fault, not the JSON.
            throw new RosSerializationException("The message is not valid UTF-8.", e);
        }
        catch (JsonException e)
        {
            throw new RosSerializationException("The message is not valid JSON: " + e.Message, e);
        }

        if (token is not JObject root)
        {
            throw new RosSerializationException($"The message is JSON {token.Type}, not an object.");
        }

        return new NewtonsoftIncomingMessage(root);
    }

    /// <inheritdoc />
    public T Deserialize<T>(ReadOnlyMemory<byte> utf8Json) => Fitting(() =>
    {
        using JsonTextReader reader = CreateReader(utf8Json);
        return Reader.Deserialize<T>(reader)!;
    });

    internal static T ToObject<T>(JToken token) => Fitting(() => token.ToObject<T>(Reader)!);

    /// <summary>
    /// Reads the UTF-8 JSON of one value (a payload found by <see cref="EnvelopeScan"/>) straight
    /// into <typeparamref name="T"/>, token for token as <see cref="ToObject{T}"/> reads the value's token tree.
    /// </summary>
    internal static T ReadPayload<T>(ReadOnlyMemory<byte> utf8) => Fitting(() =>
    {
        try
        {
            using var reader = new Utf8PayloadReader(utf8);
            return Reader.Deserialize<T>(reader)!;
        }
        catch (NotThisReaderException)
        {
            return ReadTree(utf8).ToObject<T>(Reader)!;
        }
    });

    /// <summary>The token tree of the UTF-8 JSON of one value already checked as JSON, for its raw text.</summary>
    internal static JToken ReadTree(ReadOnlyMemory<byte> utf8)
    {
        using JsonTextReader reader = CreatePayloadReader(utf8);
        return JToken.ReadFrom(reader);
    }

    private static T Fitting<T>(Func<T> read)
    {
        try
        {
            return NullFields.Checked(read());
        }
        catch (Exception e) when (e is JsonException or ArgumentException or FormatException or InvalidCastException or OverflowException)
        {
            throw new RosSerializationException($"The JSON does not fit {typeof(T).Name}: {e.Message}", e);
        }
    }

    private static JsonSerializer Create(NullValueHandling nulls, bool nonFiniteAsNull)
    {
        JsonConverter[] converters =
        {
            new RawJsonConverter(), new StringConverter(), new FloatingPointConverter(nonFiniteAsNull), new FloatingPointArrayConverter(nonFiniteAsNull), new IntegerConverter(), new BooleanConverter(), new ByteArrayConverter(), new AuthTimeConverter(),
        };
        var settings = new JsonSerializerSettings
        {
            NullValueHandling = nulls,
            Formatting = Formatting.None,
            DateParseHandling = DateParseHandling.None,
            FloatParseHandling = FloatParseHandling.Double,
            MaxDepth = 256,
        };
        foreach (JsonConverter converter in converters)
        {
            settings.Converters.Add(converter);
        }

        return JsonSerializer.Create(settings);
    }

    private static JsonTextReader CreateReader(ReadOnlyMemory<byte> utf8Json)
    {
        Stream stream = MemoryMarshal.TryGetArray(utf8Json, out ArraySegment<byte> segment)
            ? new MemoryStream(segment.Array!, segment.Offset, segment.Count, writable: false)
            : new MemoryStream(utf8Json.ToArray(), writable: false);
        return Configured(new JsonTextReader(new StreamReader(stream, Utf8)));
    }

    // Over the bytes themselves, its character buffer rented: no stream, no stream reader's buffers.
    private static JsonTextReader CreatePayloadReader(ReadOnlyMemory<byte> utf8) =>
        Configured(new JsonTextReader(new Utf8TextReader(utf8)) { ArrayPool = CharArrayPool.Instance });

    private static JsonTextReader Configured(JsonTextReader reader)
    {
        reader.DateParseHandling = DateParseHandling.None;
        reader.FloatParseHandling = FloatParseHandling.Double;
        reader.MaxDepth = 256;
        return reader;
    }
}
