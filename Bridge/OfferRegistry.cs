namespace RosSharp.Bridge;

using System;
using System.Collections.Generic;
using System.Diagnostics.CodeAnalysis;
using System.Linq;

/// <summary>
/// Which client offers each service or each action: one client per name, as a ROS graph has one
/// server per name. A client may re-advertise its own name (to change the type); another client
/// is refused. Not thread-safe: each router uses it under its own lock.
/// </summary>
internal sealed class OfferRegistry
{
    private readonly Dictionary<string, Offer> offers = new(StringComparer.Ordinal);
    private readonly string kind;

    /// <param name="kind">What is offered, for messages: <c>service</c> or <c>action</c>.</param>
    public OfferRegistry(string kind)
    {
        this.kind = kind;
    }

    public void Add(string op, BridgeConnection client, string name, string type)
    {
        if (offers.TryGetValue(name, out Offer? existing) && existing.Client != client)
        {
            throw new OperationRefusedException($"{op}: {kind} {name} is already offered by another client, with type {existing.Type}.");
        }

        offers[name] = new Offer(client, type);
    }

    public void Remove(string op, BridgeConnection client, string name)
    {
        if (!offers.TryGetValue(name, out Offer? offer) || offer.Client != client)
        {
            throw new OperationRefusedException(StatusLevel.Warning, $"{op}: this client does not offer {kind} {name}.");
        }

        offers.Remove(name);
    }

    /// <summary>Every name offered now.</summary>
    public IEnumerable<string> Names => offers.Keys;

    public bool TryGet(string name, [MaybeNullWhen(false)] out Offer offer) => offers.TryGetValue(name, out offer);

    public void RemoveAll(BridgeConnection client)
    {
        foreach (string name in offers.Where(o => o.Value.Client == client).Select(o => o.Key).ToArray())
        {
            offers.Remove(name);
        }
    }

    /// <summary>One offered name: the client answering for it and the type it declared.</summary>
    public sealed record Offer(BridgeConnection Client, string Type);
}
