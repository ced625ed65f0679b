namespace RosSharp.Tests.Packaging;

using System;
using System.Linq;
using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.Serializers;
using Xunit;

/// <summary>
/// The public types that moved from RosSharp.RosBridgeClient to RosSharp.RosBridgeProtocol are forwarded,
/// so a program compiled against the older client, whose metadata names the client's assembly,
/// still finds them.
/// </summary>
[TestKind(Kind.Packaging)]
public class TypeForwardTests
{
    [Fact]
    public void Every_public_type_that_kept_a_client_namespace_is_forwarded_from_the_client_assembly()
    {
        Type[] moved = typeof(ISerializer).Assembly.GetExportedTypes()
            .Where(type => type.Namespace?.StartsWith("RosSharp.RosBridgeClient", StringComparison.Ordinal) == true)
            .ToArray();
        Type[] forwarded = typeof(RosSocket).Assembly.GetForwardedTypes();

        Assert.NotEmpty(moved);
        Assert.All(moved, type => Assert.Contains(type, forwarded));
    }

    [Theory]
    [InlineData("RosSharp.RosBridgeClient.Operations.Publication")]
    [InlineData("RosSharp.RosBridgeClient.Serializers.MicrosoftSerializer")]
    [InlineData("RosSharp.RosBridgeClient.Serializers.IncomingMessage")]
    public void A_type_named_by_the_client_assembly_resolves_to_the_protocol_assembly(string name)
    {
        Type? type = Type.GetType(name + ", RosSharp.RosBridgeClient", throwOnError: false);

        Assert.NotNull(type);
        Assert.Equal("RosSharp.RosBridgeProtocol", type!.Assembly.GetName().Name);
    }
}
