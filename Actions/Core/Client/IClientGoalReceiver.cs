namespace RosSharp.RosBridgeClient.Actions.Core;

/// <summary>
/// The dialect's side of one goal: its handle and the caller's callbacks. The engine decides;
/// the receiver is told, in order, on the goal's own queue — never on the engine's loop.
/// </summary>
internal interface IClientGoalReceiver<TState, TFeedback, TResult>
    where TState : struct, System.Enum
    where TResult : class
{
    /// <summary>The goal now stands in <paramref name="state"/> (never terminal).</summary>
    void OnStatus(TState state, string text);

    /// <summary>A feedback for the goal, as the wire carried it.</summary>
    void OnFeedback(TFeedback message);

    /// <summary>The goal ended; <paramref name="message"/> is the server's result, <c>null</c> when it ended here.</summary>
    void OnEnd(TState state, string text, TResult? message);
}
