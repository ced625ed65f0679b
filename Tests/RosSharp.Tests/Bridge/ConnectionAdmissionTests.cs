namespace RosSharp.Tests.Bridge;

using RosSharp.Bridge;
using Xunit;

// A connection's way from a pending slot to a client slot: the auth promotes it, the deadline
// shuts it out for good, and a full bridge refuses it while it keeps the pending slot it holds.
[TestKind(Kind.Unit)]
public class ConnectionAdmissionTests
{
    private int refusals;

    [Fact]
    public void An_auth_trades_the_pending_slot_for_a_client_slot_and_the_deadline_then_does_nothing()
    {
        var slots = new ConnectionSlots(maxClients: 1, maxPending: 1, maxPerAddress: 10);
        Assert.True(slots.TryTake(pendingAuthentication: true));
        var admission = new ConnectionAdmission(slots, pendingSlot: true);
        Assert.True(admission.HoldsPendingSlot);
        Assert.False(admission.IsAuthenticated);

        Assert.True(admission.TryAuthenticate(Refuse));
        Assert.True(admission.IsAuthenticated);
        Assert.False(admission.HoldsPendingSlot);
        Assert.Equal(1, slots.Clients);
        Assert.Equal(0, slots.Pending);
        Assert.False(admission.TryTimeOut());
        Assert.Equal(0, refusals);
    }

    [Fact]
    public void After_the_deadline_an_auth_is_refused_and_the_pending_slot_is_kept_to_be_given_back()
    {
        var slots = new ConnectionSlots(maxClients: 1, maxPending: 1, maxPerAddress: 10);
        Assert.True(slots.TryTake(pendingAuthentication: true));
        var admission = new ConnectionAdmission(slots, pendingSlot: true);

        Assert.True(admission.TryTimeOut());
        Assert.False(admission.TryAuthenticate(Refuse));
        Assert.False(admission.IsAuthenticated);
        Assert.True(admission.HoldsPendingSlot);
        Assert.Equal(0, slots.Clients);
        Assert.Equal(1, slots.Pending);
        Assert.Equal(0, refusals); // the deadline closes it, not the refusal of a full bridge
    }

    [Fact]
    public void An_auth_on_a_full_bridge_is_refused_once_and_keeps_the_pending_slot()
    {
        var slots = new ConnectionSlots(maxClients: 1, maxPending: 1, maxPerAddress: 10);
        Assert.True(slots.TryTake(pendingAuthentication: false)); // another client holds the only client slot
        Assert.True(slots.TryTake(pendingAuthentication: true));
        var admission = new ConnectionAdmission(slots, pendingSlot: true);

        Assert.False(admission.TryAuthenticate(Refuse));
        Assert.Equal(1, refusals);
        Assert.False(admission.IsAuthenticated);
        Assert.True(admission.HoldsPendingSlot);
        Assert.Equal(1, slots.Clients);
        Assert.Equal(1, slots.Pending);
    }

    [Fact]
    public void Without_a_secret_the_connection_holds_a_client_slot_and_has_no_deadline()
    {
        var slots = new ConnectionSlots(maxClients: 1, maxPending: 1, maxPerAddress: 10);
        var admission = new ConnectionAdmission(slots, pendingSlot: false);

        Assert.False(admission.HoldsPendingSlot);
        Assert.False(admission.IsAuthenticated);
        Assert.False(admission.TryTimeOut());
    }

    private void Refuse() => refusals++;
}
