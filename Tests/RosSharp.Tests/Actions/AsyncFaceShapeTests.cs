namespace RosSharp.Tests.Actions;

extern alias ros2;

using System;
using System.Linq;
using System.Reflection;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient;
using RosSharp.Tests.Support;
using Xunit;
using Xunit.Abstractions;
using A1 = RosSharp.RosBridgeClient.Actions.Ros1;
using Ros1Fib = RosSharp.RosBridgeClient.MessageTypes.ActionlibTutorials;
using A2 = ros2::RosSharp.RosBridgeClient.Actions.Ros2;
using Ros2Fib = ros2::RosSharp.RosBridgeClient.MessageTypes.ActionTutorialsInterfaces;
using Ros2Status = ros2::RosSharp.RosBridgeClient.Actionlib.ActionStatus;

/// <summary>The two dialects' async faces have one shape: the same members on results and handles, and both clients disposable.</summary>
[TestKind(Kind.Integration)]
public class AsyncFaceShapeTests : LoopbackSocketTest
{
    public AsyncFaceShapeTests(ITestOutputHelper output)
        : base(output)
    {
    }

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

    [Fact]
    public async Task Disposing_a_ROS_2_client_ends_its_goal_aborted_refuses_new_goals_and_ignores_the_late_result()
    {
        await using LoopbackSession session = await StartAsync("net");
        (LoopbackBridge bridge, RosSocket socket) = session;
        string action = UniqueName.For("/fibonacci");
        var client = new A2.ActionClient<Ros2Fib.FibonacciGoal, Ros2Fib.FibonacciFeedback, Ros2Fib.FibonacciResult>(socket, action);
        A2.GoalResult<Ros2Fib.FibonacciResult>? seen = null;
        A2.GoalHandle<Ros2Fib.FibonacciFeedback, Ros2Fib.FibonacciResult> goal = client.SendGoal(new Ros2Fib.FibonacciGoal { order = 3 }, onResult: r => seen = r);
        await bridge.WaitForOpAsync("send_action_goal");
        Assert.Equal(1, client.ActiveGoals);

        await client.DisposeAsync();

        A2.GoalResult<Ros2Fib.FibonacciResult> ended = await goal.GetResultAsync(Bound);
        Assert.Equal(Ros2Status.STATUS_ABORTED, ended.Status);
        Assert.Equal("the action client was disposed", ended.Error);
        Assert.Null(ended.StatusText);
        Assert.Same(ended, seen);
        Assert.Equal(0, client.ActiveGoals);
        Assert.Throws<ObjectDisposedException>(() => client.SendGoal(new Ros2Fib.FibonacciGoal { order = 1 }));

        // The server's answer after all: the goal keeps the end it had, and the callback saw one.
        await bridge.SendAsync(LoopbackBridge.ToJson(new { op = "action_result", id = goal.GoalId, action, values = new { sequence = new[] { 0, 1, 1, 2 } }, status = 4, result = true }));
        await Poll.UntilAsync(() => socket.PendingActionGoals == 0, "the socket to take the late result", Bound);
        Assert.Equal(Ros2Status.STATUS_ABORTED, goal.Status);
        Assert.Same(ended, seen);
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
