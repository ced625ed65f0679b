namespace RosSharp.Bridge;

using System;
using System.Collections.Generic;
using System.Globalization;

/// <summary>The console program's options: <c>[--host ADDRESS] [--port N] [--max-clients N] [--fragment-size N] [--send-queue-bytes N] [--send-queue-wait S] [--auth-secret S] [--cert FILE [--cert-password P]] [--no-rosapi] [--help]</c> and the connection limits (see <see cref="Usage"/>).</summary>
internal sealed record BridgeCommandLine
{
    /// <summary>The environment variable that gives the rosauth secret when <c>--auth-secret</c> does not (keeps it out of process listings).</summary>
    public const string SecretVariable = "ROSSHARP_BRIDGE_AUTH_SECRET";

    /// <summary>The environment variable that gives the certificate's password when <c>--cert-password</c> does not.</summary>
    public const string CertificatePasswordVariable = "ROSSHARP_BRIDGE_CERT_PASSWORD";

    public const string Usage = """
        Usage: RosSharp.Bridge [--host ADDRESS] [--port N] [--max-clients N] [--fragment-size N]
                               [--send-queue-bytes N] [--send-queue-wait S]
                               [--auth-secret SECRET] [--cert FILE.pfx [--cert-password PASSWORD]]
                               [--no-rosapi] [connection limits]

        A rosbridge v2 protocol server that relays topics, services and ROS 2 actions
        between its WebSocket clients.

        Options:
          --host ADDRESS   IP address or 'localhost' to listen on (default 127.0.0.1)
          --port N         TCP port, 0 to let the system choose (default 9090)
          --max-clients N  Clients served at once; the next is refused (default 256)
          --fragment-size N  Send messages longer than N characters as 'fragment's
                           of N, as rosbridge's --max_message_size (default 10000000)
          --send-queue-bytes N  Bytes of topic messages that may wait for one slow
                           client before they are dropped, each subscription keeping
                           its newest (its queue_length); the client gets a 'status'
                           warning with the count (default 67108864, 64 MiB)
          --send-queue-wait S  Seconds to stop reading a client's next message while
                           what its last one queued for others holds a send queue past
                           half of --send-queue-bytes, so TCP slows a fast publisher to
                           its subscribers' pace; a queue that does not come down in time
                           is not waited for again until it has (default 1; 0: never)
          --auth-secret S  Require rosauth 'auth' first, checked with secret S
                           (or set ROSSHARP_BRIDGE_AUTH_SECRET)
          --cert FILE      Serve wss:// with this PKCS#12 (.pfx) certificate
          --cert-password P  The certificate's password (or ROSSHARP_BRIDGE_CERT_PASSWORD)
          --no-rosapi      Do not answer /rosapi/action_servers (as a bridge without rosapi)
          -h, --help       Show this help and exit

        Connection limits (times in seconds, fractions allowed):
          --auth-timeout S      With --auth-secret: close a connection that has not sent a
                                valid 'auth' within S (default 5)
          --max-pending-auth N  With --auth-secret: connections waiting to authenticate at
                                once, not counted in --max-clients; the next is refused
                                (default 64)
          --idle-timeout S      Close a connection that sends nothing for S (default: never,
                                as a subscriber may only listen)
          --max-per-address N   WebSockets from one IP address at once; the next upgrade
                                gets HTTP 429 (default 64; raise it behind a reverse proxy).
                                Its TCP connections of any kind, counted from accept to
                                close, may number N + 8; the next is closed at once
          --max-http-connections N  Connections not yet WebSockets (sending their
                                upgrade request), from all addresses, at once; the next is
                                closed (default 256)
          --header-timeout S    Time to send the HTTP upgrade request's headers (default 5)
          --keep-alive-timeout S  Time a connection may stay open without a request,
                                before it becomes a WebSocket (default 10)

        Prints 'Listening on ws://HOST:PORT' (wss:// with --cert) once it accepts connections;
        Ctrl+C stops it.
        """;

    // Each option that takes a value, and how it changes the options; null means the value is not a valid number.
    private static readonly Dictionary<string, Func<RosBridgeServerOptions, string, RosBridgeServerOptions?>> Setters = new(StringComparer.Ordinal)
    {
        ["--host"] = (options, value) => options with { Host = value },
        ["--port"] = (options, value) => Number(value, 0, 65535) is { } port ? options with { Port = port } : null,
        ["--max-clients"] = (options, value) => Number(value, 1, int.MaxValue) is { } max ? options with { MaxClients = max } : null,
        ["--fragment-size"] = (options, value) => Number(value, 1, int.MaxValue) is { } size ? options with { FragmentSize = size } : null,
        ["--send-queue-bytes"] = (options, value) => long.TryParse(value, NumberStyles.None, CultureInfo.InvariantCulture, out long bytes) && bytes >= 1 ? options with { MaxSendQueueBytes = bytes } : null,
        ["--send-queue-wait"] = (options, value) => (value == "0" ? TimeSpan.Zero : Seconds(value)) is { } time ? options with { SendQueueWait = time } : null,
        ["--auth-secret"] = (options, value) => options with { AuthenticationSecret = value },
        ["--cert"] = (options, value) => options with { CertificatePath = value },
        ["--cert-password"] = (options, value) => options with { CertificatePassword = value },
        ["--auth-timeout"] = (options, value) => Seconds(value) is { } time ? options with { AuthenticationTimeout = time } : null,
        ["--max-pending-auth"] = (options, value) => Number(value, 1, int.MaxValue) is { } max ? options with { MaxPendingAuthentications = max } : null,
        ["--idle-timeout"] = (options, value) => Seconds(value) is { } time ? options with { IdleTimeout = time } : null,
        ["--max-per-address"] = (options, value) => Number(value, 1, int.MaxValue) is { } max ? options with { MaxConnectionsPerAddress = max } : null,
        ["--max-http-connections"] = (options, value) => Number(value, 1, int.MaxValue) is { } max ? options with { MaxHttpConnections = max } : null,
        ["--header-timeout"] = (options, value) => Seconds(value) is { } time ? options with { RequestHeadersTimeout = time } : null,
        ["--keep-alive-timeout"] = (options, value) => Seconds(value) is { } time ? options with { KeepAliveTimeout = time } : null,
    };

    // The options whose value is a time in seconds.
    private static readonly HashSet<string> TimeOptions = new(StringComparer.Ordinal)
    {
        "--auth-timeout", "--idle-timeout", "--header-timeout", "--keep-alive-timeout",
    };

    public RosBridgeServerOptions Options { get; init; } = RosBridgeServerOptions.Default;

    public bool ShowHelp { get; init; }

    /// <summary>
    /// The options in <paramref name="args"/>, with the secret and certificate password taken from
    /// <paramref name="environment"/> when the arguments do not give them; <paramref name="error"/>
    /// says what is wrong when they cannot be read.
    /// </summary>
    public static BridgeCommandLine? Parse(string[] args, out string? error, Func<string, string?>? environment = null)
    {
        environment ??= static _ => null;
        string? secret = environment(SecretVariable);
        string? password = environment(CertificatePasswordVariable);
        var result = new BridgeCommandLine
        {
            Options = RosBridgeServerOptions.Default with
            {
                AuthenticationSecret = string.IsNullOrEmpty(secret) ? null : secret,
                CertificatePassword = string.IsNullOrEmpty(password) ? null : password,
            },
        };
        error = null;
        for (int i = 0; i < args.Length; i++)
        {
            string arg = args[i];
            string name = arg;
            string? value = null;
            int equals = arg.IndexOf('=', StringComparison.Ordinal);
            if (arg.StartsWith("--", StringComparison.Ordinal) && equals > 0)
            {
                name = arg[..equals];
                value = arg[(equals + 1)..];
            }

            if (name is "-h" or "--help")
            {
                result = result with { ShowHelp = true };
                continue;
            }

            if (arg == "--no-rosapi")
            {
                result = result with { Options = result.Options with { Rosapi = false } };
                continue;
            }

            if (!Setters.TryGetValue(name, out Func<RosBridgeServerOptions, string, RosBridgeServerOptions?>? set))
            {
                error = $"unknown option '{arg}'";
                return null;
            }

            if (!TryValue(args, ref i, ref value, name, out error))
            {
                return null;
            }

            RosBridgeServerOptions? options = set(result.Options, value!);
            if (options is null)
            {
                error = name == "--port" ? $"--port takes a number from 0 to 65535, not '{value}'"
                    : name == "--send-queue-wait" ? $"--send-queue-wait takes 0 or a number of seconds from 0.001 to {MaxSeconds}, not '{value}'"
                    : TimeOptions.Contains(name) ? $"{name} takes a number of seconds from 0.001 to {MaxSeconds}, not '{value}'"
                    : $"{name} takes a positive number, not '{value}'";
                return null;
            }

            result = result with { Options = options };
        }

        return result;
    }

    // Timers take at most int.MaxValue milliseconds; below a millisecond a time is none.
    private const int MaxSeconds = int.MaxValue / 1000;

    private static TimeSpan? Seconds(string value) =>
        double.TryParse(value, NumberStyles.AllowDecimalPoint, CultureInfo.InvariantCulture, out double seconds) && seconds >= 0.001 && seconds <= MaxSeconds
            ? TimeSpan.FromSeconds(seconds)
            : null;

    private static int? Number(string value, int min, int max) =>
        int.TryParse(value, NumberStyles.None, CultureInfo.InvariantCulture, out int number) && number >= min && number <= max ? number : null;

    private static bool TryValue(string[] args, ref int i, ref string? value, string name, out string? error)
    {
        error = null;
        if (value is null)
        {
            if (i + 1 >= args.Length || args[i + 1].StartsWith("--", StringComparison.Ordinal))
            {
                error = $"{name} needs a value";
                return false;
            }

            value = args[++i];
        }

        if (value.Length == 0)
        {
            error = $"{name} needs a value";
            return false;
        }

        return true;
    }
}
