namespace RosSharp.Tests.Actions;

extern alias ros2;

using System;
using System.Linq;
using System.Reflection;
using Xunit;
using A1 = RosSharp.RosBridgeClient.Actions.Ros1;
using Ros1Fib = RosSharp.RosBridgeClient.MessageTypes.ActionlibTutorials;
using A2 = ros2::RosSharp.RosBridgeClient.Actions.Ros2;
using Ros2Fib = ros2::RosSharp.RosBridgeClient.MessageTypes.ActionTutorialsInterfaces;

/// <summary>The two dialects' async faces have one shape: the same members on results and handles, and both clients disposable.</summary>
[TestKind(Kind.Unit)]
public class AsyncFaceShapeTests
{
    [Theory]
    [InlineData(typeof(A1.GoalResult<Ros1Fib.FibonacciResult>), typeof(A2.GoalResult<Ros2Fib.FibonacciResult>))]
    [InlineData(typeof(A1.GoalHandle<Ros1Fib.FibonacciFeedback, Ros1Fib.FibonacciResult>), typeof(A2.GoalHandle<Ros2Fib.FibonacciFeedback, Ros2Fib.FibonacciResult>))]
    public void Results_and_handles_of_both_dialects_have_the_same_public_members(Type ros1, Type ros2)
    {
        Assert.Equal(Shape(ros1), Shape(ros2));
    }

    [Fact]
    public void Both_action_clients_are_disposable_both_ways()
    {
        foreach (Type client in new[] { typeof(A1.ActionClient<,,>), typeof(A2.ActionClient<,,>) })
        {
            Assert.Contains(typeof(IDisposable), client.GetInterfaces());
            Assert.Contains(typeof(IAsyncDisposable), client.GetInterfaces());
        }
    }

    /// <summary>Each public instance member's name, with the type of each property whose type does not name its dialect.</summary>
    private static string[] Shape(Type type) =>
        type.GetMembers(BindingFlags.Public | BindingFlags.Instance)
            .Where(m => m is PropertyInfo or MethodInfo { IsSpecialName: false })
            .Where(m => m.GetCustomAttribute<ObsoleteAttribute>() is null && m.DeclaringType == type)
            .Where(m => m.Name is not ("Equals" or "GetHashCode" or "ToString" or "Deconstruct" or "<Clone>$" or "EqualityContract" or "PrintMembers"))
            .Select(m => m is PropertyInfo p && Plain(p.PropertyType) is { } plain ? $"{m.Name}: {plain}" : m.Name)
            .Distinct()
            .OrderBy(n => n, StringComparer.Ordinal)
            .ToArray();

    /// <summary>A type that is the same in both dialects (string, bool, DateTime?), by name; <c>null</c> for one of a dialect's own or a generic one.</summary>
    private static string? Plain(Type type) =>
        Nullable.GetUnderlyingType(type) is { } underlying ? underlying.Name + "?"
        : type.IsGenericType || (type.Namespace ?? "").StartsWith("RosSharp", StringComparison.Ordinal) ? null
        : type.Name;
}
