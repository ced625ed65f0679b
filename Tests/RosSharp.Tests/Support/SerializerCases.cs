namespace RosSharp.Tests.Support;

using System;
using RosSharp.RosBridgeClient.Serializers;
using Xunit;

/// <summary>The built-in serializers by name, so theories show which one failed.</summary>
public static class SerializerCases
{
    /// <summary>Every built-in serializer's name, as theory data.</summary>
    public static TheoryData<string> Names => new() { MicrosoftSerializer.Instance.Name, NewtonsoftSerializer.Instance.Name };

    /// <summary>The serializer called <paramref name="name"/>.</summary>
    public static ISerializer ByName(string name) => name switch
    {
        "microsoft" => MicrosoftSerializer.Instance,
        "newtonsoft" => NewtonsoftSerializer.Instance,
        _ => throw new ArgumentException($"No serializer is called '{name}'.", nameof(name)),
    };

    /// <summary>The serializer that is not <paramref name="name"/>, to check that each reads what the other writes.</summary>
    public static ISerializer Other(string name) => name == "microsoft" ? NewtonsoftSerializer.Instance : MicrosoftSerializer.Instance;
}
