namespace RosSharp.Bridge;

using System;
using System.Security.Cryptography;
using System.Text;
using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.Operations;
using RosSharp.RosBridgeClient.Serializers;

/// <summary>
/// Checks a client's <c>auth</c> operation against the bridge's secret by the rosauth rules: the
/// MAC must match, the bridge's clock must be before <c>end</c>, and <c>t</c> must be within the
/// allowed clock skew of it.
/// </summary>
internal sealed class AuthenticationCheck
{
    private readonly string secret;
    private readonly TimeSpan skew;

    public AuthenticationCheck(string secret, TimeSpan skew)
    {
        this.secret = secret;
        this.skew = skew;
    }

    /// <summary>Why the <c>auth</c> in <paramref name="fields"/> is refused, or <c>null</c> when it is valid.</summary>
    public string? Refusal(OperationReader fields, IncomingMessage message)
    {
        string mac = fields.RequireString("mac");
        string client = fields.RequireString("client");
        string dest = fields.RequireString("dest");
        string rand = fields.RequireString("rand");
        string level = fields.RequireString("level");
        long? t = Seconds(message, "t");
        long? end = Seconds(message, "end");
        if (t is null || end is null)
        {
            return "auth: 't' and 'end' must be times ({secs, nsecs}) or whole seconds";
        }

        long now = DateTimeOffset.UtcNow.ToUnixTimeSeconds();
        if (end.Value <= now)
        {
            return "auth: expired ('end' has passed)";
        }

        if (Math.Abs(t.Value - now) > (long)Math.Ceiling(skew.TotalSeconds))
        {
            return "auth: 't' is too far from the bridge's clock";
        }

        string expected = RosAuthentication.ComputeMac(secret, client, dest, rand, t.Value, level, end.Value);
        bool matches = CryptographicOperations.FixedTimeEquals(Encoding.ASCII.GetBytes(expected), Encoding.ASCII.GetBytes(mac.ToLowerInvariant()));
        return matches ? null : "auth: wrong MAC";
    }

    // rosbridge sends times as {secs, nsecs} (ROS 1) or {sec, nanosec} (ROS 2); a bare number is taken as seconds.
    private static long? Seconds(IncomingMessage message, string field)
    {
        MessagePayload? payload = message.GetPayload(field);
        try
        {
            switch (payload?.Kind)
            {
                case FieldKind.Number:
                    return (long)Math.Floor(payload.Deserialize<double>());
                case FieldKind.Object:
                    var time = payload.Deserialize<AuthTime>();
                    if (time.secs == 0)
                    {
                        time.secs = payload.Deserialize<Ros2Time>().sec;
                    }

                    return time.secs;
                default:
                    return null;
            }
        }
        catch (RosSerializationException)
        {
            return null;
        }
    }

#pragma warning disable CA1812, IDE1006, SA1300 // Created by the serializer; field names are the protocol's own.
    private sealed class Ros2Time
    {
        public long sec { get; set; }
    }
#pragma warning restore CA1812, IDE1006, SA1300
}
