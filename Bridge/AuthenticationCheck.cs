namespace RosSharp.Bridge;

using System;
using System.Collections.Generic;
using System.Security.Cryptography;
using System.Text;
using RosSharp.RosBridgeProtocol;
using RosSharp.RosBridgeClient.Operations;
using RosSharp.RosBridgeClient.Serializers;

/// <summary>
/// Checks a client's <c>auth</c> operation against the bridge's secret by the rosauth rules: the
/// MAC must match, the bridge's clock must be before <c>end</c>, and <c>t</c> must be within the
/// allowed clock skew of it. Unlike rosauth, an <c>auth</c> is good once: a valid one whose
/// <c>(client, rand, t)</c> was already seen is refused for as long as it would otherwise pass.
/// </summary>
internal sealed class AuthenticationCheck
{
    /// <summary>
    /// How many accepted auths are remembered at most. Each is remembered only while its <c>t</c>
    /// is within the skew (seconds), so this many within that window is already far beyond a
    /// robot's clients; at the cap new auths are refused rather than old ones forgotten early,
    /// which would let them be replayed.
    /// </summary>
    public const int DefaultCapacity = 10_000;

    private readonly string secret;
    private readonly TimeSpan skew;
    private readonly TimeProvider clock;
    private readonly int capacity;
    private readonly object gate = new();

    // Accepted auths, each until the Unix second at which it would be refused anyway.
    private readonly Dictionary<(string Client, string Rand, long T), long> seen = new();
    private readonly PriorityQueue<(string Client, string Rand, long T), long> expiries = new();

    public AuthenticationCheck(string secret, TimeSpan skew, TimeProvider? clock = null, int capacity = DefaultCapacity)
    {
        this.secret = secret;
        this.skew = skew;
        this.clock = clock ?? TimeProvider.System;
        this.capacity = capacity;
    }

    /// <summary>How many accepted auths are remembered now.</summary>
    public int Remembered
    {
        get
        {
            lock (gate)
            {
                return seen.Count;
            }
        }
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
            return "auth: 't' and 'end' must be seconds since the Unix epoch";
        }

        long now = clock.GetUtcNow().ToUnixTimeSeconds();
        if (end.Value <= now)
        {
            return "auth: expired ('end' has passed)";
        }

        long window = (long)Math.Ceiling(skew.TotalSeconds);
        if (Math.Abs(t.Value - now) > window)
        {
            return "auth: 't' is too far from the bridge's clock";
        }

        string expected = RosAuthMac.Compute(secret, client, dest, rand, t.Value, level, end.Value);
        bool matches = CryptographicOperations.FixedTimeEquals(Encoding.ASCII.GetBytes(expected), Encoding.ASCII.GetBytes(mac.ToLowerInvariant()));
        if (!matches)
        {
            return "auth: wrong MAC";
        }

        // Only auths with the right MAC are remembered, so only holders of the secret can fill the table.
        // The first second at which the checks above refuse it on their own: then it may be forgotten.
        return Remember((client, rand, t.Value), Math.Min(t.Value + window + 1, end.Value), now);
    }

    private string? Remember((string Client, string Rand, long T) key, long expiry, long now)
    {
        lock (gate)
        {
            while (expiries.TryPeek(out (string, string, long) oldest, out long until) && until <= now)
            {
                expiries.Dequeue();
                seen.Remove(oldest);
            }

            if (seen.ContainsKey(key))
            {
                return "auth: already used (the same client, rand and t were accepted before)";
            }

            if (seen.Count >= capacity)
            {
                return $"auth: the bridge remembers {capacity} recent auths and is full; try again in a few seconds";
            }

            seen.Add(key, expiry);
            expiries.Enqueue(key, expiry);
            return null;
        }
    }

    // Whole or fractional seconds, as rosbridge's clients send them (rosauth's MAC covers the whole
    // seconds), or the {secs, nsecs} and {sec, nanosec} objects of earlier clients of this library.
    private static long? Seconds(IncomingMessage message, string field)
    {
        MessagePayload? payload = message.GetPayload(field);
        if (payload?.Kind is not (FieldKind.Number or FieldKind.Object))
        {
            return null;
        }

        try
        {
            return payload.Deserialize<AuthTime>().secs;
        }
        catch (RosSerializationException)
        {
            return null;
        }
    }
}
