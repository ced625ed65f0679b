extern alias SourceGenerator;

namespace RosSharp.Tests.MessageGeneration;

using System;
using System.IO;
using System.Threading.Tasks;
using RosSharp.Tests.Packaging;
using Xunit;
using RosMessageGenerator = SourceGenerator::RosSharp.MessageGeneration.SourceGenerator.RosMessageGenerator;

/// <summary>The generator in a real <c>dotnet build</c>, where the props carry the metadata and its errors fail the build.</summary>
[TestKind(Kind.Programs)]
public class SourceGeneratorBuildTests
{
    [Fact(Timeout = 240_000)]
    public async Task A_malformed_definition_fails_the_build_with_an_error_at_its_file_and_line()
    {
        using TemporaryFolder folder = TemporaryFolder.Create("rossharp-srcgen");
        // Empty files stop MSBuild from taking this repository's or anyone's Directory.Build.*.
        File.WriteAllText(folder.PathOf("Directory.Build.props"), "<Project />\n");
        File.WriteAllText(folder.PathOf("Directory.Build.targets"), "<Project />\n");
        Directory.CreateDirectory(folder.PathOf("demo_msgs", "msg"));
        string bad = folder.PathOf("demo_msgs", "msg", "Bad.msg");
        File.WriteAllText(bad, "# a reading\nint32 a\nfloat65 b\n");
        // The dialect comes only from the item's metadata, so the props must have made it visible.
        File.WriteAllText(folder.PathOf("Consumer.csproj"), $"""
            <Project Sdk="Microsoft.NET.Sdk">
              <Import Project="{SourceTree.PathOf("MessageGeneration", "SourceGenerator", "build", "RosSharp.MessageGeneration.SourceGenerator.props")}" />
              <PropertyGroup>
                <TargetFramework>net10.0</TargetFramework>
              </PropertyGroup>
              <ItemGroup>
                <Analyzer Include="{typeof(RosMessageGenerator).Assembly.Location}" />
                <AdditionalFiles Include="demo_msgs/msg/*.msg" RosDialect="ros2" />
              </ItemGroup>
            </Project>
            """);

        ChildProcessResult result = await ChildProcess.RunDotnetAsync(folder.Path, TimeSpan.FromSeconds(180), null, "build", "-nologo");

        Assert.True(result.ExitCode != 0, "the build passed:\n" + result.Tail());
        Assert.Contains($"{bad}(3,1): error RSMG001: unknown primitive type 'float65'", result.Output, StringComparison.Ordinal);
        Assert.DoesNotContain("RSMG002", result.Output, StringComparison.Ordinal);
        Assert.DoesNotContain("warning CS9057", result.Output, StringComparison.Ordinal);
    }
}
