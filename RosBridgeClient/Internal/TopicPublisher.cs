namespace RosSharp.RosBridgeClient.Internal;

/// <summary>An advertisement a socket made: the topic and type its publishes go out on.</summary>
internal sealed class TopicPublisher
{
    public TopicPublisher(string topic, string type)
    {
        Topic = topic;
        Type = type;
    }

    public string Topic { get; }

    public string Type { get; }
}
