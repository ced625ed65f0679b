namespace RosSharp.Bridge;

/// <summary>
/// The levels of rosbridge's <c>status</c> messages, in rising order of severity. A client's
/// <c>set_level</c> picks the least severe level it still wants; <c>none</c> silences all.
/// </summary>
internal sealed class StatusLevel
{
    public static readonly StatusLevel Info = new("info", 0);
    public static readonly StatusLevel Warning = new("warning", 1);
    public static readonly StatusLevel Error = new("error", 2);
    public static readonly StatusLevel None = new("none", 3);

    private StatusLevel(string name, int rank)
    {
        Name = name;
        Rank = rank;
    }

    /// <summary>The level's name on the wire.</summary>
    public string Name { get; }

    private int Rank { get; }

    /// <summary>The level named <paramref name="name"/>, or <c>null</c> for an unknown name.</summary>
    public static StatusLevel? Parse(string name) => name switch
    {
        "info" => Info,
        "warning" => Warning,
        "error" => Error,
        "none" => None,
        _ => null,
    };

    /// <summary>Whether a client that asked for this level wants a message of <paramref name="level"/>.</summary>
    public bool Admits(StatusLevel level) => this != None && level.Rank >= Rank;

    /// <inheritdoc />
    public override string ToString() => Name;
}
