namespace RosSharp.Bridge;

using System;
using System.Threading;

/// <summary>
/// Where one connection stands with the bridge's <see cref="ConnectionSlots"/>: on a pending slot
/// while it has still to authenticate, on a client slot once it has (or from the start on a bridge
/// without a secret), and whether its deadline to authenticate has passed.
/// </summary>
internal sealed class ConnectionAdmission
{
    private readonly ConnectionSlots slots;

    // The authentication deadline's timer and the read loop (handling an auth) both move this
    // connection between slots; the lock makes each move one step, so a deadline that passes as
    // the auth is checked either closes the connection or lets it in, never both.
    private readonly object gate = new();
    private bool pendingSlot;
    private bool timedOut;

    // Written under gate, read without it (every message checks it).
    private int authenticated;

    /// <summary>Admission for a connection that already holds a slot: a pending one when <paramref name="pendingSlot"/>, a client slot otherwise.</summary>
    public ConnectionAdmission(ConnectionSlots slots, bool pendingSlot)
    {
        this.slots = slots;
        this.pendingSlot = pendingSlot;
    }

    /// <summary>The most clients the bridge serves at once, for the refusal of one that authenticated when all were taken.</summary>
    public int MaxClients => slots.MaxClients;

    /// <summary>Whether the connection holds a pending slot (it has to authenticate yet) rather than a client slot.</summary>
    public bool HoldsPendingSlot
    {
        get
        {
            lock (gate)
            {
                return pendingSlot;
            }
        }
    }

    /// <summary>Whether the client has passed the <c>auth</c> check.</summary>
    public bool IsAuthenticated => Volatile.Read(ref authenticated) != 0;

    /// <summary>
    /// Records that the client passed the <c>auth</c> check, trading its pending slot for a
    /// client slot. <c>false</c> when its deadline passed first, or when no client slot is free:
    /// then <paramref name="refuseFull"/> runs, under the lock, so the deadline cannot close the
    /// connection for another reason in between.
    /// </summary>
    public bool TryAuthenticate(Action refuseFull)
    {
        lock (gate)
        {
            if (timedOut)
            {
                return false;
            }

            if (pendingSlot && !slots.TryPromote())
            {
                refuseFull();
                return false;
            }

            pendingSlot = false;
            Volatile.Write(ref authenticated, 1);
            return true;
        }
    }

    /// <summary>
    /// The deadline to authenticate passed: <c>true</c> when the connection still holds a pending
    /// slot, and is then to be closed; a later <see cref="TryAuthenticate"/> fails.
    /// </summary>
    public bool TryTimeOut()
    {
        lock (gate)
        {
            if (!pendingSlot)
            {
                return false;
            }

            timedOut = true;
            return true;
        }
    }
}
