namespace RosSharp.Tests.Bridge;

using System;
using RosSharp.Bridge;
using Xunit;

/// <summary>The console bridge's command line, parsed in process: the options each flag sets and the flags it refuses.</summary>
[TestKind(Kind.Unit)]
public class BridgeCommandLineTests
{
    [Fact]
    public void The_command_line_reads_host_and_port_in_both_spellings()
    {
        BridgeCommandLine? parsed = BridgeCommandLine.Parse(new[] { "--host", "0.0.0.0", "--port=9191" }, out string? error);

        Assert.Null(error);
        Assert.Equal("0.0.0.0", parsed!.Options.Host);
        Assert.Equal(9191, parsed.Options.Port);
        Assert.False(parsed.ShowHelp);
    }

    [Fact]
    public void The_command_line_turns_rosapi_off_only_when_asked()
    {
        BridgeCommandLine? plain = BridgeCommandLine.Parse(new[] { "--port", "0" }, out _);
        BridgeCommandLine? withoutRosapi = BridgeCommandLine.Parse(new[] { "--no-rosapi", "--port", "0" }, out string? error);

        Assert.Null(error);
        Assert.True(plain!.Options.Rosapi);
        Assert.False(withoutRosapi!.Options.Rosapi);
        Assert.Equal(0, withoutRosapi.Options.Port);
    }

    [Fact]
    public void The_command_line_reads_limits_secret_and_certificate_and_takes_secrets_from_the_environment()
    {
        BridgeCommandLine? parsed = BridgeCommandLine.Parse(new[] { "--max-clients", "3", "--fragment-size", "4096", "--send-queue-bytes", "5000000000", "--cert", "bridge.pfx" }, out string? error, name => name switch
        {
            BridgeCommandLine.SecretVariable => "from the environment",
            BridgeCommandLine.CertificatePasswordVariable => "pfx password",
            _ => null,
        });
        BridgeCommandLine? overridden = BridgeCommandLine.Parse(new[] { "--auth-secret=given", "--cert-password", "p" }, out _, _ => "ignored");

        Assert.Null(error);
        Assert.Equal(3, parsed!.Options.MaxClients);
        Assert.Equal(4096, parsed.Options.FragmentSize);
        Assert.Equal(5_000_000_000, parsed.Options.MaxSendQueueBytes);
        Assert.Equal(64L * 1024 * 1024, overridden!.Options.MaxSendQueueBytes);
        Assert.Equal("bridge.pfx", parsed.Options.CertificatePath);
        Assert.Equal("from the environment", parsed.Options.AuthenticationSecret);
        Assert.Equal("pfx password", parsed.Options.CertificatePassword);
        Assert.Equal("given", overridden!.Options.AuthenticationSecret);
        Assert.Equal("p", overridden.Options.CertificatePassword);
        Assert.DoesNotContain("from the environment", parsed.Options.ToString());
        Assert.Null(BridgeCommandLine.Parse(new[] { "--max-clients", "0" }, out string? refused));
        Assert.Contains("--max-clients", refused);
        Assert.Null(BridgeCommandLine.Parse(new[] { "--fragment-size", "0" }, out string? noSize));
        Assert.Contains("--fragment-size", noSize);
        Assert.Null(BridgeCommandLine.Parse(new[] { "--send-queue-bytes", "0" }, out string? noQueue));
        Assert.Contains("--send-queue-bytes takes a positive number", noQueue);
    }

    [Fact]
    public void The_command_line_reads_the_connection_limits_and_idle_stays_off_unless_asked()
    {
        BridgeCommandLine? parsed = BridgeCommandLine.Parse(
            new[] { "--auth-timeout", "2.5", "--max-pending-auth=7", "--idle-timeout", "60", "--max-per-address", "3", "--max-http-connections", "99", "--header-timeout", "4", "--keep-alive-timeout", "8" },
            out string? error);

        Assert.Null(error);
        Assert.Equal(TimeSpan.FromSeconds(2.5), parsed!.Options.AuthenticationTimeout);
        Assert.Equal(7, parsed.Options.MaxPendingAuthentications);
        Assert.Equal(TimeSpan.FromMinutes(1), parsed.Options.IdleTimeout);
        Assert.Equal(3, parsed.Options.MaxConnectionsPerAddress);
        Assert.Equal(99, parsed.Options.MaxHttpConnections);
        Assert.Equal(TimeSpan.FromSeconds(4), parsed.Options.RequestHeadersTimeout);
        Assert.Equal(TimeSpan.FromSeconds(8), parsed.Options.KeepAliveTimeout);
        Assert.Null(BridgeCommandLine.Parse(Array.Empty<string>(), out _)!.Options.IdleTimeout);
        Assert.Null(BridgeCommandLine.Parse(new[] { "--idle-timeout", "0" }, out string? zero));
        Assert.Equal("--idle-timeout takes a number of seconds from 0.001 to 2147483, not '0'", zero);
        Assert.Null(BridgeCommandLine.Parse(new[] { "--auth-timeout", "soon" }, out string? word));
        Assert.Contains("--auth-timeout", word);
        Assert.Contains("--max-per-address", BridgeCommandLine.Usage);
    }
}
