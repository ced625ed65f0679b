namespace RosSharp.Bridge;

using System;
using System.Linq;
using System.Text.Json;
using RosSharp.RosBridgeClient.Serializers;

/// <summary>
/// A request to an action's <c>_action/cancel_goal</c> service (<c>action_msgs/srv/CancelGoal</c>):
/// <c>{goal_info: {goal_id: {uuid}, stamp: {sec, nanosec}}}</c>, every part optional. As ROS 2 reads
/// it: a zero uuid and a zero stamp cancel every goal; a nonzero stamp, every goal accepted at or
/// before it; a nonzero uuid, that goal too.
/// </summary>
internal sealed class CancelGoalRequest
{
    private CancelGoalRequest(bool namesGoal, DateTimeOffset? acceptedBy)
    {
        NamesGoal = namesGoal;
        AcceptedBy = acceptedBy;
    }

    /// <summary>Whether the request names one goal by its uuid.</summary>
    public bool NamesGoal { get; }

    /// <summary>The stamp, when it is not zero: goals accepted at or before it are canceled.</summary>
    public DateTimeOffset? AcceptedBy { get; }

    /// <summary>Whether every goal is canceled (zero uuid, zero stamp).</summary>
    public bool CancelsAll => !NamesGoal && AcceptedBy is null;

    /// <exception cref="FormatException">The request is not of that shape.</exception>
    public static CancelGoalRequest Parse(RawJson args)
    {
        using JsonDocument document = JsonDocument.Parse(args.Text);
        JsonElement goalInfo = Member(document.RootElement, "goal_info");
        bool namesGoal = Member(Member(goalInfo, "goal_id"), "uuid") switch
        {
            { ValueKind: JsonValueKind.Undefined or JsonValueKind.Null } => false,
            { ValueKind: JsonValueKind.String } text => text.TryGetBytesFromBase64(out byte[]? bytes) ? bytes.Any(b => b != 0) : throw new FormatException("goal_info.goal_id.uuid is not base64"),
            { ValueKind: JsonValueKind.Array } list => list.EnumerateArray().Any(b => b.ValueKind != JsonValueKind.Number || b.GetInt32() != 0),
            _ => throw new FormatException("goal_info.goal_id.uuid is neither base64 text nor a list of numbers"),
        };
        JsonElement stamp = Member(goalInfo, "stamp");
        long seconds = Number(stamp, "sec");
        long nanoseconds = Number(stamp, "nanosec");
        DateTimeOffset? acceptedBy = seconds == 0 && nanoseconds == 0
            ? null
            : DateTimeOffset.FromUnixTimeSeconds(seconds).AddTicks(nanoseconds / 100);
        return new CancelGoalRequest(namesGoal, acceptedBy);
    }

    /// <summary>Whether a goal accepted at <paramref name="accepted"/> is among those canceled (the bridge knows no goal by a ROS uuid).</summary>
    public bool Selects(DateTimeOffset accepted) => CancelsAll || (AcceptedBy is { } by && accepted <= by);

    private static JsonElement Member(JsonElement element, string name) => element.ValueKind switch
    {
        JsonValueKind.Object => element.TryGetProperty(name, out JsonElement value) ? value : default,
        JsonValueKind.Undefined or JsonValueKind.Null => default,
        _ => throw new FormatException($"expected an object holding '{name}', found {element.ValueKind}"),
    };

    private static long Number(JsonElement stamp, string name) => Member(stamp, name) switch
    {
        { ValueKind: JsonValueKind.Undefined or JsonValueKind.Null } => 0,
        { ValueKind: JsonValueKind.Number } number when number.TryGetInt64(out long value) => value,
        _ => throw new FormatException($"goal_info.stamp.{name} is not an integer"),
    };
}
