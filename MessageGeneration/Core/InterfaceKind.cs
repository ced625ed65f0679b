namespace RosSharp.MessageGeneration;

/// <summary>What a definition file declares, as its extension says.</summary>
public enum InterfaceKind
{
    /// <summary>A <c>.msg</c> file: one message.</summary>
    Message,

    /// <summary>A <c>.srv</c> file: a request and a response, split by <c>---</c>.</summary>
    Service,

    /// <summary>An <c>.action</c> file: a goal, a result and a feedback, split by <c>---</c>.</summary>
    Action,
}
