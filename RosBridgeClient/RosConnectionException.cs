namespace RosSharp.RosBridgeClient;

using System;
using System.Net.Sockets;

/// <summary>
/// The connection to the rosbridge server could not be opened, or broke. The message names the
/// server's address and the cause, for example
/// <c>Cannot reach rosbridge at ws://localhost:9090/: connection refused.</c>
/// </summary>
public sealed class RosConnectionException : Exception
{
    /// <summary>Creates the exception for <paramref name="uri"/> with the cause in words.</summary>
    public RosConnectionException(Uri uri, string cause, Exception? innerException = null)
        : base($"Cannot reach rosbridge at {uri}: {cause}.", innerException)
    {
        Uri = uri;
        Cause = cause;
    }

    /// <summary>The server's address.</summary>
    public Uri Uri { get; }

    /// <summary>The cause in words (<c>connection refused</c>, <c>timed out after 10 s</c>, …).</summary>
    public string Cause { get; }

    internal static string Describe(Exception e)
    {
        for (Exception? inner = e; inner is not null; inner = inner.InnerException)
        {
            if (inner is System.Security.Authentication.AuthenticationException tls)
            {
                return "the TLS handshake failed (the server's certificate is not trusted unless a RemoteCertificateValidationCallback accepts it): " + tls.Message.TrimEnd('.');
            }

            if (inner is SocketException socketError)
            {
                return socketError.SocketErrorCode switch
                {
                    SocketError.ConnectionRefused => "connection refused",
                    SocketError.HostNotFound or SocketError.NoData => "host not found",
                    SocketError.TimedOut => "timed out",
                    SocketError.NetworkUnreachable or SocketError.HostUnreachable => "network unreachable",
                    _ => socketError.Message,
                };
            }
        }

        return Describe(e.Message);
    }

    internal static string Describe(string message)
    {
        // websocket-sharp reports a refused TCP connect only in prose.
        return message.IndexOf("refused", StringComparison.OrdinalIgnoreCase) >= 0 ? "connection refused" : message.TrimEnd('.');
    }
}
