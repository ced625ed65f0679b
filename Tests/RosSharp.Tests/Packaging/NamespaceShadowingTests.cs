namespace RosSharp.Tests.Packaging;

using System.Linq;
using Microsoft.CodeAnalysis;
using Microsoft.CodeAnalysis.CSharp;
using RosSharp.MessageGeneration;
using RosSharp.Tests.MessageGeneration;
using Xunit;

/// <summary>
/// A namespace that a RosSharp assembly adds directly under <c>RosSharp</c> is seen by every
/// simple name in ROS#-shaped code inside <c>RosSharp.RosBridgeClient</c> before that code's own
/// using directives: a namespace <c>RosSharp.Protocol</c> would turn ROS#'s
/// <c>RosSharp.RosBridgeClient.Protocols.Protocol</c> enum, as its Unity connector uses it, into
/// CS0118 ("is a namespace but is used like a type").
/// </summary>
[TestKind(Kind.Unit)]
public class NamespaceShadowingTests
{
    private const string ConnectorShapedCode = """
        using RosSharp.RosBridgeClient.Protocols;

        namespace RosSharp.RosBridgeClient.Protocols
        {
            public enum Protocol { WebSocketSharp, WebSocketNET, WebSocketUWP }
        }

        namespace RosSharp.RosBridgeClient
        {
            public class Connector
            {
                public Protocol protocol = Protocol.WebSocketNET;
                public string Serializer = nameof(RosSharp.RosBridgeClient.Serializers.ISerializer);
            }
        }
        """;

    [Theory]
    [InlineData(RosDialect.Ros1)]
    [InlineData(RosDialect.Ros2)]
    public void ROS_sharp_code_naming_its_Protocol_enum_inside_RosBridgeClient_compiles_against_every_package(RosDialect dialect)
    {
        CSharpCompilation compilation = GeneratedAssembly.Compilation("connector", dialect, new[] { CSharpSyntaxTree.ParseText(ConnectorShapedCode) });

        Assert.Contains(compilation.References, reference => reference.Display?.EndsWith("RosSharp.RosBridgeProtocol.dll", System.StringComparison.Ordinal) == true);
        Diagnostic[] errors = compilation.GetDiagnostics().Where(diagnostic => diagnostic.Severity == DiagnosticSeverity.Error).ToArray();
        Assert.True(errors.Length == 0, string.Join("\n", errors.Select(error => error.ToString())));
    }
}
