namespace RosSharp.RosBridgeClient.Serializers;

using System;
using System.Text.Encodings.Web;
using System.Text.Json;
using System.Text.Json.Serialization;
using RosSharp.RosBridgeProtocol.Buffers;
using RosSharp.RosBridgeClient.Serializers.SystemTextJson;

/// <summary>The default serializer, on System.Text.Json.</summary>
public sealed class MicrosoftSerializer : ISerializer
{
    /// <summary>One shared instance; the serializer holds no per-call state.</summary>
    public static MicrosoftSerializer Instance { get; } = new();

    internal static readonly JsonSerializerOptions Options = CreateOptions(nonFiniteAsNull: false);

    // For a strict-JSON peer: NaN and the infinities as null. Reading is the same either way.
    private static readonly JsonSerializerOptions NullOptions = CreateOptions(nonFiniteAsNull: true);

    /// <summary>A serializer that writes NaN and the infinities as <c>NaN</c>, <c>Infinity</c> and <c>-Infinity</c>, as <see cref="Instance"/> does.</summary>
    public MicrosoftSerializer()
    {
    }

    /// <summary>A serializer that writes NaN and the infinities as <paramref name="nonFiniteAsNull"/> says.</summary>
    /// <param name="nonFiniteAsNull">
    /// <c>true</c> to write them as <c>null</c>, for a peer that reads strict JSON only; rosbridge
    /// refuses a message with <c>null</c> in a float field, so a bridge then never gets it.
    /// <c>false</c> (the default) to write the bare words Python's json (and so rosbridge) reads.
    /// </param>
    public MicrosoftSerializer(bool nonFiniteAsNull) => NonFiniteAsNull = nonFiniteAsNull;

    /// <summary>Whether NaN and the infinities are written as <c>null</c> rather than as <c>NaN</c>, <c>Infinity</c> and <c>-Infinity</c>.</summary>
    public bool NonFiniteAsNull { get; }

    private JsonSerializerOptions WriteOptions => NonFiniteAsNull ? NullOptions : Options;

    /// <inheritdoc />
    public string Name => "microsoft";

    /// <inheritdoc />
    public byte[] Serialize<T>(T value)
    {
        // The runtime type, not T: a Message passed as its base class must keep its fields.
        return value is null
            ? JsonSerializer.SerializeToUtf8Bytes<object?>(null, WriteOptions)
            : JsonSerializer.SerializeToUtf8Bytes(value, value.GetType(), WriteOptions);
    }

    /// <summary>
    /// Serializes <paramref name="value"/> as <see cref="Serialize{T}"/> does, byte for byte, into an
    /// array rented from the shared pool; the caller returns it there once done with it.
    /// NaN and the infinities go out as <c>null</c> when <paramref name="nonFiniteAsNull"/>.
    /// </summary>
    internal static (byte[] Buffer, int Length) SerializePooled(object value, bool nonFiniteAsNull = false)
    {
        JsonSerializerOptions options = nonFiniteAsNull ? NullOptions : Options;
        // Small to start: the outgoing queue counts the whole rented array against its bound.
        var output = new PooledBufferWriter(512);
        try
        {
            using (var writer = new Utf8JsonWriter(output, new JsonWriterOptions { Encoder = options.Encoder, Indented = options.WriteIndented, MaxDepth = options.MaxDepth }))
            {
                JsonSerializer.Serialize(writer, value, value.GetType(), options);
            }

            return output.Detach();
        }
        finally
        {
            output.Release();
        }
    }

    /// <inheritdoc />
    public IncomingMessage Parse(ReadOnlyMemory<byte> utf8Json) => Parse(utf8Json, rented: null);

    /// <summary>
    /// Parses as <see cref="Parse(ReadOnlyMemory{byte})"/> does, over <paramref name="utf8Json"/>
    /// in <paramref name="rented"/>, an array of <see cref="System.Buffers.ArrayPool{T}.Shared"/>
    /// that goes back there with the document (its elements read from it), or at once when the
    /// parse fails.
    /// </summary>
    internal static IncomingMessage Parse(ReadOnlyMemory<byte> utf8Json, byte[]? rented)
    {
        try
        {
            JsonDocument document = ParseDocument(utf8Json, out bool nonFiniteLiterals);
            return new MicrosoftIncomingMessage(document, rented, nonFiniteLiterals);
        }
        catch
        {
            if (rented is not null)
            {
                System.Buffers.ArrayPool<byte>.Shared.Return(rented);
            }

            throw;
        }
    }

    private static JsonDocument ParseDocument(ReadOnlyMemory<byte> utf8Json, out bool nonFiniteLiterals)
    {
        nonFiniteLiterals = false;
        // JsonDocument checks the UTF-8 of strings only when they are read; a bad byte would then
        // surface as an InvalidOperationException on the receive loop, far from here.
        if (!Utf8Text.IsValid(utf8Json.Span))
        {
            throw new RosSerializationException("The message is not valid UTF-8.");
        }

        JsonDocument document;
        try
        {
            document = JsonDocument.Parse(utf8Json, new JsonDocumentOptions { MaxDepth = 256 });
        }
        catch (JsonException e)
        {
            // Only what fails to parse is scanned for Python's bare NaN and Infinity.
            byte[] rewritten = NonFiniteLiterals.Replace(utf8Json.Span) ?? throw new RosSerializationException("The message is not valid JSON: " + e.Message, e);
            try
            {
                document = JsonDocument.Parse(rewritten, new JsonDocumentOptions { MaxDepth = 256 });
                nonFiniteLiterals = true;
            }
            catch (JsonException)
            {
                throw new RosSerializationException("The message is not valid JSON: " + e.Message, e);
            }
        }

        if (document.RootElement.ValueKind != JsonValueKind.Object)
        {
            JsonValueKind kind = document.RootElement.ValueKind;
            document.Dispose();
            throw new RosSerializationException($"The message is JSON {kind}, not an object.");
        }

        return document;
    }

    /// <inheritdoc />
    public T Deserialize<T>(ReadOnlyMemory<byte> utf8Json)
    {
        try
        {
            return NullFields.Checked(JsonSerializer.Deserialize<T>(utf8Json.Span, Options)!);
        }
        catch (JsonException) when (NonFiniteLiterals.Replace(utf8Json.Span) is { } rewritten)
        {
            return Deserialize<T>(rewritten);
        }
        catch (Exception e) when (e is JsonException or InvalidOperationException or NotSupportedException or FormatException or OverflowException)
        {
            throw new RosSerializationException($"The JSON does not fit {typeof(T).Name}: {e.Message}", e);
        }
    }

    internal static T DeserializeElement<T>(JsonElement element)
    {
        try
        {
            return NullFields.Checked(element.Deserialize<T>(Options)!);
        }
        catch (Exception e) when (e is JsonException or InvalidOperationException or NotSupportedException or FormatException or OverflowException)
        {
            throw new RosSerializationException($"The JSON does not fit {typeof(T).Name}: {e.Message}", e);
        }
    }

    private static JsonSerializerOptions CreateOptions(bool nonFiniteAsNull)
    {
        var options = new JsonSerializerOptions
        {
            IncludeFields = true,
            DefaultIgnoreCondition = JsonIgnoreCondition.WhenWritingNull,
            // Strings go through StringConverter; this encoder is left for property names.
            Encoder = JavaScriptEncoder.UnsafeRelaxedJsonEscaping,
            NumberHandling = JsonNumberHandling.Strict,
        };
        options.Converters.Add(new RawJsonConverter());
        options.Converters.Add(new StringConverter());
        options.Converters.Add(new ByteArrayConverter());
        options.Converters.Add(new DoubleConverter(nonFiniteAsNull));
        options.Converters.Add(new SingleConverter(nonFiniteAsNull));
        options.Converters.Add(new AuthTimeConverter());
        return options;
    }
}
