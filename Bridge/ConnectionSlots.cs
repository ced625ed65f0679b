namespace RosSharp.Bridge;

using System.Collections.Generic;
using System.Net;
using System.Net.WebSockets;
using System.Threading;

/// <summary>
/// The bridge's count of what its connections hold: a place per address, and either a client
/// slot (<see cref="RosBridgeServerOptions.MaxClients"/>) or, while a connection has still to
/// authenticate, a pending slot (<see cref="RosBridgeServerOptions.MaxPendingAuthentications"/>).
/// Unauthenticated sockets thus cannot take the places of clients that can authenticate.
/// </summary>
internal sealed class ConnectionSlots
{
    /// <summary>WebSocket close status 1013, "try again later": the refusal is about load, not about the client.</summary>
    public const WebSocketCloseStatus TryAgainLater = (WebSocketCloseStatus)1013;

    /// <summary>
    /// How many accepted connections an address may have beyond <see cref="MaxPerAddress"/>: room
    /// for its next upgrade requests to be answered with a 429 that says why, rather than be
    /// closed without a word, while its WebSockets are at their limit.
    /// </summary>
    public const int RefusalRoom = 8;

    private readonly int maxClients;
    private readonly int maxPending;
    private readonly int maxPerAddress;
    private readonly object gate = new();
    private readonly Dictionary<string, int> perAddress = new(System.StringComparer.Ordinal);
    private readonly Dictionary<string, int> acceptedPerAddress = new(System.StringComparer.Ordinal);
    private int clients;
    private int pending;

    public ConnectionSlots(int maxClients, int maxPending, int maxPerAddress)
    {
        this.maxClients = maxClients;
        this.maxPending = maxPending;
        this.maxPerAddress = maxPerAddress;
    }

    /// <summary>The most clients served at once.</summary>
    public int MaxClients => maxClients;

    /// <summary>The most connections waiting to authenticate at once.</summary>
    public int MaxPending => maxPending;

    /// <summary>The most connections from one address at once.</summary>
    public int MaxPerAddress => maxPerAddress;

    /// <summary>The most accepted TCP connections from one address at once, WebSockets or not: <see cref="MaxPerAddress"/> + <see cref="RefusalRoom"/>.</summary>
    public long MaxAcceptedPerAddress => (long)maxPerAddress + RefusalRoom;

    /// <summary>The key an address is counted under: IPv4-mapped IPv6 addresses as IPv4, so a dual-stack listener counts a host once.</summary>
    public static string AddressKey(IPAddress? ip) =>
        (ip is { IsIPv4MappedToIPv6: true } ? ip.MapToIPv4() : ip)?.ToString() ?? "an unknown address";

    /// <summary>The close reason for a client refused because all client slots are taken.</summary>
    public static string FullReason(int maxClients) => $"the bridge is full: at most {maxClients} clients";

    /// <summary>How many connections hold a client slot now.</summary>
    public int Clients => Volatile.Read(ref clients);

    /// <summary>How many connections wait to authenticate now.</summary>
    public int Pending => Volatile.Read(ref pending);

    /// <summary>Counts one more WebSocket (upgrade request) from <paramref name="address"/>, unless it already has the most allowed.</summary>
    public bool TryEnterAddress(string address) => TryEnter(perAddress, address, maxPerAddress);

    /// <summary>Counts one WebSocket from <paramref name="address"/> less.</summary>
    public void LeaveAddress(string address) => Leave(perAddress, address);

    /// <summary>Counts one more accepted TCP connection from <paramref name="address"/>, unless it already has <see cref="MaxAcceptedPerAddress"/>.</summary>
    public bool TryAccept(string address) => TryEnter(acceptedPerAddress, address, MaxAcceptedPerAddress);

    /// <summary>Counts one accepted TCP connection from <paramref name="address"/> less; called once, when it closes.</summary>
    public void LeaveAccepted(string address) => Leave(acceptedPerAddress, address);

    /// <summary>How many accepted TCP connections from <paramref name="address"/> are open now.</summary>
    public int AcceptedFrom(string address)
    {
        lock (gate)
        {
            return acceptedPerAddress.TryGetValue(address, out int count) ? count : 0;
        }
    }

    /// <summary>Takes a client slot, or a pending one when <paramref name="pendingAuthentication"/>; <c>false</c> when none is free.</summary>
    public bool TryTake(bool pendingAuthentication) =>
        pendingAuthentication ? TryIncrement(ref pending, maxPending) : TryIncrement(ref clients, maxClients);

    /// <summary>Trades a pending slot for a client slot when one is free; otherwise the pending slot is kept.</summary>
    public bool TryPromote()
    {
        if (!TryIncrement(ref clients, maxClients))
        {
            return false;
        }

        Interlocked.Decrement(ref pending);
        return true;
    }

    /// <summary>Gives back a client slot, or a pending one when <paramref name="pendingAuthentication"/>.</summary>
    public void Release(bool pendingAuthentication)
    {
        if (pendingAuthentication)
        {
            Interlocked.Decrement(ref pending);
        }
        else
        {
            Interlocked.Decrement(ref clients);
        }
    }

    private bool TryEnter(Dictionary<string, int> counts, string address, long max)
    {
        lock (gate)
        {
            counts.TryGetValue(address, out int count);
            if (count >= max)
            {
                return false;
            }

            counts[address] = count + 1;
            return true;
        }
    }

    private void Leave(Dictionary<string, int> counts, string address)
    {
        lock (gate)
        {
            if (counts.TryGetValue(address, out int count) && count > 1)
            {
                counts[address] = count - 1;
            }
            else
            {
                // Gone at zero, so addresses seen once do not pile up.
                counts.Remove(address);
            }
        }
    }

    private static bool TryIncrement(ref int counter, int max)
    {
        while (true)
        {
            int current = Volatile.Read(ref counter);
            if (current >= max)
            {
                return false;
            }

            if (Interlocked.CompareExchange(ref counter, current + 1, current) == current)
            {
                return true;
            }
        }
    }
}
