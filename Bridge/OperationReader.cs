namespace RosSharp.Bridge;

using System.Text.Json;
using RosSharp.RosBridgeProtocol;
using RosSharp.RosBridgeClient.Serializers;

/// <summary>
/// Reads the fields of one received operation and refuses, with a message naming the operation
/// and the field, any that is missing or of the wrong JSON kind. Values leave as strings, numbers
/// and <see cref="RawJson"/>, so nothing downstream holds on to the parsed document.
/// </summary>
internal readonly struct OperationReader
{
    /// <summary><c>{}</c>: the empty result or request rosbridge hands on where it has nothing else.</summary>
    public static readonly RawJson EmptyObject = new("{}");

    private readonly IncomingMessage message;

    public OperationReader(IncomingMessage message, string op)
    {
        this.message = message;
        Op = op;
    }

    public string Op { get; }

    public string RequireString(string field) =>
        message.GetString(field) ?? throw Refuse(field, "a string");

    public string? OptionalString(string field) => IsAbsent(field)
        ? null
        : message.GetString(field) ?? throw Refuse(field, "a string");

    public bool RequireBoolean(string field) =>
        message.GetBoolean(field) ?? throw Refuse(field, "true or false");

    public bool? OptionalBoolean(string field) => IsAbsent(field)
        ? null
        : message.GetBoolean(field) ?? throw Refuse(field, "true or false");

    public long RequireInteger(string field, long min, long max) =>
        Bounded(field, message.GetInt64(field) ?? throw Refuse(field, "an integer"), min, max);

    public long? OptionalInteger(string field, long min, long max) => IsAbsent(field)
        ? null
        : Bounded(field, message.GetInt64(field) ?? throw Refuse(field, "an integer"), min, max);

    public double? OptionalNumber(string field) => IsAbsent(field)
        ? null
        : message.GetDouble(field) ?? throw Refuse(field, "a number");

    /// <summary>Any JSON value, forwarded verbatim; <c>null</c> when the field is missing.</summary>
    public RawJson? OptionalJson(string field) =>
        message.GetPayload(field) is { } payload ? new RawJson(payload.GetRawText()) : null;

    public RawJson RequireJson(string field) =>
        OptionalJson(field) ?? throw Refuse(field, "a JSON value");

    /// <summary>
    /// Any JSON value as parsed: over the received frame's UTF-8 bytes, so it must not outlive the
    /// dispatch of that frame. From another serializer's message, the value is parsed from its text.
    /// </summary>
    public JsonElement RequireElement(string field)
    {
        if (IncomingMessages.TryGetElement(message, field, out JsonElement value) is { } present)
        {
            return present ? value : throw Refuse(field, "a JSON value");
        }

        using JsonDocument document = JsonDocument.Parse(RequireJson(field).Text);
        return document.RootElement.Clone();
    }

    /// <summary>
    /// An advertiser's answer <c>values</c>: the object, or <c>null</c> when absent. rosbridge
    /// type-checks this field as a dict (<c>action_result.py</c>, <c>service_response.py</c>) and
    /// drops the whole message otherwise, JSON null included; then <paramref name="refusal"/> says
    /// why (with the text, if it was one), so the router can end what waits on the answer before
    /// refusing it.
    /// </summary>
    public RawJson? AnswerValues(string field, out string? refusal)
    {
        FieldKind kind = message.KindOf(field);
        refusal = null;
        if (kind == FieldKind.Object)
        {
            return OptionalJson(field);
        }

        if (kind != FieldKind.Missing)
        {
            string? text = kind == FieldKind.String ? message.GetString(field) : null;
            string shown = text is null ? "" : $" (\"{(text.Length > 200 ? text[..200] + "…" : text)}\")";
            refusal = $"{Op}: the field '{field}' is {Found(kind)}{shown}; it must be an object (the result or response message).";
        }

        return null;
    }

    /// <summary>
    /// A request's arguments, forwarded verbatim; <c>{}</c> when missing or null. rosbridge always
    /// hands an advertiser a whole request (it fills in ROS defaults), and clients such as
    /// roslibjs rely on finding an object there.
    /// </summary>
    public RawJson Arguments(string field) =>
        IsAbsent(field) ? EmptyObject : OptionalJson(field)!;

    // JSON null counts as absent for optional fields, as rosbridge's own .get(field, default) does.
    private bool IsAbsent(string field) => message.KindOf(field) is FieldKind.Missing or FieldKind.Null;

    private long Bounded(string field, long value, long min, long max) => value >= min && value <= max
        ? value
        : throw new OperationRefusedException($"{Op}: the field '{field}' is {value}; it must be between {min} and {max}.");

    private OperationRefusedException Refuse(string field, string expected) =>
        new($"{Op}: the field '{field}' is {Found(message.KindOf(field))}; it must be {expected}.");

    private static string Found(FieldKind kind) =>
        kind switch
        {
            FieldKind.Missing => "missing",
            FieldKind.Null => "null",
            FieldKind.String => "a string",
            FieldKind.Number => "a number",
            FieldKind.Boolean => "a boolean",
            FieldKind.Object => "an object",
            FieldKind.Array => "an array",
            _ => kind.ToString(),
        };
}
