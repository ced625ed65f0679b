namespace RosSharp.Bridge;

using System.Net;
using System.Threading.Tasks;
using Microsoft.AspNetCore.Connections;
using Microsoft.Extensions.Logging;
using RosSharp.RosBridgeProtocol;

/// <summary>
/// Kestrel connection middleware that counts each accepted TCP connection against its address
/// from accept to close, and closes one past <see cref="ConnectionSlots.MaxAcceptedPerAddress"/>
/// at once, before any byte of it is read (or, with TLS, any handshake done).
/// </summary>
/// <remarks>
/// Kestrel's own cap (<see cref="RosBridgeServerOptions.MaxHttpConnections"/>) counts connections
/// from every address together, and the bridge's count of WebSockets sees a connection only once
/// its upgrade request has arrived; without this, one address that opens connections and sends
/// nothing would fill Kestrel's cap and lock every other address out until its timeouts.
/// </remarks>
internal sealed class AcceptedConnectionLimit
{
    private readonly ConnectionSlots slots;
    private readonly RepeatLimiter refusals;
    private readonly ILogger logger;

    public AcceptedConnectionLimit(ConnectionSlots slots, RepeatLimiter refusals, ILogger logger)
    {
        this.slots = slots;
        this.refusals = refusals;
        this.logger = logger;
    }

    /// <summary>Wraps the rest of the listener's pipeline (TLS, HTTP, the WebSocket) in the count.</summary>
    public ConnectionDelegate Wrap(ConnectionDelegate next) => connection => OnConnectionAsync(connection, next);

    private async Task OnConnectionAsync(ConnectionContext connection, ConnectionDelegate next)
    {
        string address = ConnectionSlots.AddressKey((connection.RemoteEndPoint as IPEndPoint)?.Address);
        if (!slots.TryAccept(address))
        {
            // Returning without calling next makes Kestrel close the socket now; nothing is read,
            // so a refusal costs no timeout and no parse.
            Warn(address);
            return;
        }

        try
        {
            await next(connection).ConfigureAwait(false);
        }
        finally
        {
            // next ends when the connection does, upgraded or not: the one place it is released.
            slots.LeaveAccepted(address);
        }
    }

    // One line per address and interval: a flood is thousands of connections from one address.
    private void Warn(string address)
    {
        if (!refusals.Admit($"Closed connections from {address} at its limit of accepted connections", out string? summary))
        {
            return;
        }

        if (summary is not null)
        {
            logger.LogWarning("Refused connections: {Summary}", summary);
        }

        logger.LogWarning(
            "Closed a connection from {Address} as soon as it was accepted: the address already has {MaxAccepted} TCP connections open ({MaxPerAddress} per address, plus {Room} to answer refused upgrades), WebSockets or not.",
            address,
            slots.MaxAcceptedPerAddress,
            slots.MaxPerAddress,
            ConnectionSlots.RefusalRoom);
    }
}
