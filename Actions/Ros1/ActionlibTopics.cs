namespace RosSharp.RosBridgeClient.Actions.Ros1;

using System;
using RosSharp.RosBridgeClient.Actions.Core;
using RosSharp.RosBridgeClient.MessageTypes.Actionlib;

/// <summary>The five topics of an actionlib action and the types that travel on them.</summary>
internal sealed class ActionlibTopics
{
    private const string ActionSuffix = "Action";

    private ActionlibTopics(string actionName, string actionType)
    {
        ActionName = actionName;
        ActionType = actionType;
        Goal = actionName + "/goal";
        Cancel = actionName + "/cancel";
        Status = actionName + "/status";
        Feedback = actionName + "/feedback";
        Result = actionName + "/result";
        GoalType = actionType + "Goal";
        FeedbackType = actionType + "Feedback";
        ResultType = actionType + "Result";
    }

    public string ActionName { get; }

    /// <summary><c>pkg/FooAction</c>, as roslibjs names an actionlib action's type.</summary>
    public string ActionType { get; }

    public string Goal { get; }

    public string Cancel { get; }

    public string Status { get; }

    public string Feedback { get; }

    public string Result { get; }

    public string GoalType { get; }

    public string FeedbackType { get; }

    public string ResultType { get; }

    public static string CancelType => GoalID.RosMessageName;

    public static string StatusType => GoalStatusArray.RosMessageName;

    /// <summary>
    /// Ends subscriptions and advertisements when a client or server stops. On a closed socket
    /// there is nothing to tell: the bridge forgets a connection's topics with it.
    /// </summary>
    public static void Withdraw(RosSocket socket, string?[] subscriptions, string?[] advertisements)
    {
        if (socket.State == RosSocketState.Closed)
        {
            return;
        }

        try
        {
            foreach (string? id in subscriptions)
            {
                if (id is not null)
                {
                    socket.Unsubscribe(id);
                }
            }

            foreach (string? id in advertisements)
            {
                if (id is not null)
                {
                    socket.Unadvertise(id);
                }
            }
        }
        catch (RosConnectionException)
        {
            // Closed meanwhile: as above.
        }
    }

    /// <param name="actionName">The action, for example <c>/fibonacci</c>.</param>
    /// <param name="actionType">
    /// <c>pkg/FooAction</c>; by default derived from the goal's name (<c>pkg/FooGoal</c>), the
    /// convention every generated actionlib package follows.
    /// </param>
    public static ActionlibTopics For<TGoal>(string actionName, string? actionType)
        where TGoal : Message
    {
        if (string.IsNullOrWhiteSpace(actionName))
        {
            throw new ArgumentException("An action name is required.", nameof(actionName));
        }

        if (actionType is not null && !actionType.EndsWith(ActionSuffix, StringComparison.Ordinal))
        {
            throw new ArgumentException($"An actionlib action type ends in 'Action' (pkg/FooAction), unlike '{actionType}'.", nameof(actionType));
        }

        // "/fibonacci/" and "/fibonacci" are the same action; the topics hang below it.
        string name = actionName.Length > 1 ? actionName.TrimEnd('/') : actionName;
        return new ActionlibTopics(name, actionType ?? ActionTypeNames.BaseOf<TGoal>() + ActionSuffix);
    }
}
