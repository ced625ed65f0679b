namespace RosSharp.Tests;

using System;
using System.Collections.Generic;
using System.Linq;
using System.Reflection;
using Xunit;

/// <summary>
/// Every test class names exactly one <see cref="Kind"/>: a class with none would run in no lane
/// but the full one, and a class with two would run in a lane whose needs it does not meet.
/// </summary>
[TestKind(Kind.Unit)]
public class TestKindTests
{
    [Fact]
    public void Every_class_with_tests_names_exactly_one_kind()
    {
        string[] wrong = TestClasses()
            .Select(type => (Type: type, Kinds: KindsOf(type)))
            .Where(found => found.Kinds.Count != 1)
            .Select(found => $"{found.Type.FullName}: {(found.Kinds.Count == 0 ? "no kind" : string.Join(", ", found.Kinds))}")
            .OrderBy(line => line, StringComparer.Ordinal)
            .ToArray();

        Assert.True(wrong.Length == 0, "Each test class needs exactly one [TestKind(Kind.…)]:\n" + string.Join("\n", wrong));
    }

    [Fact]
    public void The_census_finds_the_test_classes_and_reads_their_kinds()
    {
        // Guards the test above against passing because it looked at nothing.
        Type[] classes = TestClasses().ToArray();

        Assert.Contains(typeof(TestKindTests), classes);
        Assert.True(classes.Length > 100, $"only {classes.Length} test classes found");
        Assert.Equal(new[] { "Unit" }, KindsOf(typeof(TestKindTests)));
        Assert.Empty(KindsOf(typeof(Kindless)));
        Assert.Equal(new[] { "Integration", "Unit" }, KindsOf(typeof(TwoKinds)).OrderBy(kind => kind, StringComparer.Ordinal));
    }

    /// <summary>Every class in this assembly that declares or inherits a fact or theory (RealRos1Fact and the like included).</summary>
    private static IEnumerable<Type> TestClasses() =>
        typeof(TestKindTests).Assembly.GetTypes()
            .Where(type => type.IsClass && !type.IsAbstract)
            .Where(type => type.GetMethods(BindingFlags.Public | BindingFlags.NonPublic | BindingFlags.Instance | BindingFlags.Static)
                .Any(method => method.IsDefined(typeof(FactAttribute), inherit: true)));

    /// <summary>The kinds a class names, by <see cref="TestKindAttribute"/> or by a plain <c>[Trait("Kind", …)]</c>.</summary>
    private static List<string> KindsOf(Type type)
    {
        var kinds = type.GetCustomAttributes<TestKindAttribute>(inherit: true).Select(attribute => attribute.Kind.ToString()).ToList();
        kinds.AddRange(type.GetCustomAttributesData()
            .Where(data => data.AttributeType == typeof(TraitAttribute)
                && data.ConstructorArguments.Count == 2
                && (string?)data.ConstructorArguments[0].Value == TestKindDiscoverer.TraitName)
            .Select(data => (string?)data.ConstructorArguments[1].Value ?? ""));
        return kinds;
    }

    private sealed class Kindless
    {
    }

    [TestKind(Kind.Unit)]
    [Trait("Kind", "Integration")]
    private sealed class TwoKinds
    {
    }
}
