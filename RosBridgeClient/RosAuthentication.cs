namespace RosSharp.RosBridgeClient;

using System;
using System.Security.Cryptography;
using RosSharp.RosBridgeProtocol;
using RosSharp.RosBridgeClient.Operations;

/// <summary>
/// The rosauth scheme of the rosbridge <c>auth</c> operation: a MAC that proves the client knows
/// the secret it shares with the bridge, without sending the secret.
/// </summary>
/// <remarks>
/// The MAC is the lowercase hexadecimal SHA-512 of the UTF-8 text
/// <c>secret + client + dest + rand + t + level + end</c>, where <c>t</c> and <c>end</c> are whole
/// seconds since the Unix epoch written as decimal integers. The bridge accepts it while its clock
/// is before <c>end</c> and close to <c>t</c>.
/// </remarks>
/// <example>
/// <code>
/// await socket.ConnectAsync();
/// await socket.AuthenticateAsync(RosAuthentication.Create(secret, "192.168.1.20", "192.168.1.10", "user", TimeSpan.FromMinutes(5)));
/// </code>
/// </example>
public static class RosAuthentication
{
    private const int RandomBytes = 16;

    /// <summary>
    /// An <c>auth</c> operation for now, valid for <paramref name="validFor"/>, with a fresh random
    /// <c>rand</c>; send it first, with <see cref="RosSocket.AuthenticateAsync(Authentication)"/>.
    /// Create one per connection: this project's bridge refuses an <c>auth</c> it has already accepted.
    /// </summary>
    /// <param name="secret">The secret shared with the bridge.</param>
    /// <param name="client">The client's address, as the bridge's side agreed to expect it.</param>
    /// <param name="dest">The bridge's address.</param>
    /// <param name="level">The user level, for example <c>user</c> or <c>admin</c>.</param>
    /// <param name="validFor">How long from now the authentication stays valid; positive.</param>
    public static Authentication Create(string secret, string client, string dest, string level, TimeSpan validFor)
    {
        if (validFor <= TimeSpan.Zero)
        {
            throw new ArgumentOutOfRangeException(nameof(validFor), validFor, "An authentication must be valid for some time.");
        }

        DateTimeOffset now = DateTimeOffset.UtcNow;
        return Create(secret, client, dest, level, NewRandom(), now, now + validFor);
    }

    /// <summary>An <c>auth</c> operation with every field given, for tests and for clients that keep their own clock.</summary>
    /// <param name="secret">The secret shared with the bridge.</param>
    /// <param name="client">The client's address.</param>
    /// <param name="dest">The bridge's address.</param>
    /// <param name="level">The user level.</param>
    /// <param name="rand">A random text that makes the MAC unique.</param>
    /// <param name="t">The time of the request.</param>
    /// <param name="end">When the authentication expires.</param>
    public static Authentication Create(string secret, string client, string dest, string level, string rand, DateTimeOffset t, DateTimeOffset end)
    {
        AuthTime time = ToAuthTime(t);
        AuthTime until = ToAuthTime(end);
        return new Authentication
        {
            mac = ComputeMac(secret, client, dest, rand, time.secs, level, until.secs),
            client = client,
            dest = dest,
            rand = rand,
            t = time,
            level = level,
            end = until,
        };
    }

    /// <summary>The rosauth MAC of these fields: lowercase hexadecimal SHA-512, 128 characters.</summary>
    /// <param name="secret">The shared secret.</param>
    /// <param name="client">The client's address.</param>
    /// <param name="dest">The bridge's address.</param>
    /// <param name="rand">The random text.</param>
    /// <param name="tSeconds">The request's time, whole seconds since the Unix epoch.</param>
    /// <param name="level">The user level.</param>
    /// <param name="endSeconds">The expiry, whole seconds since the Unix epoch.</param>
    public static string ComputeMac(string secret, string client, string dest, string rand, long tSeconds, string level, long endSeconds)
    {
        // One computation for both ends: the bridge checks with the same code.
        return RosAuthMac.Compute(secret, client, dest, rand, tSeconds, level, endSeconds);
    }

    private static AuthTime ToAuthTime(DateTimeOffset time)
    {
        long ticks = time.UtcTicks - DateTimeOffset.UnixEpoch.UtcTicks;
        long secs = Math.DivRem(ticks, TimeSpan.TicksPerSecond, out long rest);
        return new AuthTime { secs = secs, nsecs = rest * 100 };
    }

    private static string NewRandom()
    {
        byte[] bytes = new byte[RandomBytes];
        using (var random = RandomNumberGenerator.Create())
        {
            random.GetBytes(bytes);
        }

        return RosAuthMac.ToHex(bytes);
    }
}
