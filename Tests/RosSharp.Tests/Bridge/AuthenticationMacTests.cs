namespace RosSharp.Tests.Bridge;

using System;
using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.Operations;
using Xunit;

/// <summary>The mac a client's auth carries is the one rosauth computes from the same fields.</summary>
[TestKind(Kind.Unit)]
public class AuthenticationMacTests
{
    private const string Secret = "a secret only the tests share";

    [Fact]
    public void The_mac_is_the_lowercase_hex_sha512_of_the_fields_concatenated_with_times_in_whole_seconds()
    {
        Authentication auth = RosAuthentication.Create(Secret, "10.0.0.2", "10.0.0.1", "admin", "r4nd", DateTimeOffset.FromUnixTimeMilliseconds(1_700_000_000_250), DateTimeOffset.FromUnixTimeSeconds(1_700_000_600));

        byte[] expected = System.Security.Cryptography.SHA512.HashData(System.Text.Encoding.UTF8.GetBytes(Secret + "10.0.0.2" + "10.0.0.1" + "r4nd" + "1700000000" + "admin" + "1700000600"));
        Assert.Equal(Convert.ToHexString(expected).ToLowerInvariant(), auth.mac);
        Assert.Equal(1_700_000_000, auth.t.secs);
        Assert.Equal(250_000_000, auth.t.nsecs);
        Assert.Equal(1_700_000_600, auth.end.secs);
    }

    [Fact]
    public void The_protocols_mac_is_the_one_the_client_sends_and_the_bridge_checks()
    {
        string mac = RosSharp.RosBridgeProtocol.RosAuthMac.Compute(Secret, "10.0.0.2", "10.0.0.1", "r4nd", 1_700_000_000, "admin", 1_700_000_600);

        byte[] expected = System.Security.Cryptography.SHA512.HashData(System.Text.Encoding.UTF8.GetBytes(Secret + "10.0.0.2" + "10.0.0.1" + "r4nd" + "1700000000" + "admin" + "1700000600"));
        Assert.Equal(Convert.ToHexString(expected).ToLowerInvariant(), mac);
        Assert.Equal(mac, RosAuthentication.ComputeMac(Secret, "10.0.0.2", "10.0.0.1", "r4nd", 1_700_000_000, "admin", 1_700_000_600));
    }
}
