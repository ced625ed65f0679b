namespace RosSharp.Bridge;

/// <summary>A snapshot of one connected client, for diagnostics and tests.</summary>
/// <param name="Number">The bridge's number for the client, as its log lines give it.</param>
/// <param name="Remote">The client's address and port.</param>
/// <param name="QueuedMessages">How many messages wait in its send queue.</param>
/// <param name="DroppedMessages">How many topic and action feedback messages it lost so far because it did not keep up (see <see cref="RosBridgeServerOptions.MaxSendQueueBytes"/>); the client is told the same counts in <c>status</c> warnings.</param>
/// <param name="IsAuthenticated">Whether it passed the <c>auth</c> check (always <c>false</c> on a bridge without a secret).</param>
/// <param name="FragmentedMessages">How many messages it was sent as <c>fragment</c> series (see <see cref="RosBridgeServerOptions.FragmentSize"/>).</param>
/// <param name="QueuedBytes">How many bytes wait in its send queue (bounded by <see cref="RosBridgeServerOptions.MaxSendQueueBytes"/> for topic traffic and as much again for messages that are never dropped).</param>
/// <param name="SentMessages">How many messages the bridge has handed to its socket so far; one that stays put while messages queue up means the client has stopped reading.</param>
public sealed record RosBridgeConnectionStatistics(long Number, string Remote, int QueuedMessages, long DroppedMessages, bool IsAuthenticated, long FragmentedMessages, long QueuedBytes, long SentMessages);
