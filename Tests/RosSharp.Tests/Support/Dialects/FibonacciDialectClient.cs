namespace RosSharp.Tests.Support.Dialects;

using System;
using System.Threading.Tasks;

/// <summary>An async-face Fibonacci client of either ROS generation, seen through <see cref="FibonacciDialect"/>.</summary>
public sealed class FibonacciDialectClient : IAsyncDisposable
{
    private readonly Func<int, Action<int[]>?, Task<FibonacciDialectGoal>> send;
    private readonly IAsyncDisposable client;

    /// <summary>Wraps <paramref name="client"/>, whose goals <paramref name="send"/> sends.</summary>
    public FibonacciDialectClient(IAsyncDisposable client, Func<int, Action<int[]>?, Task<FibonacciDialectGoal>> send)
    {
        this.client = client;
        this.send = send;
    }

    /// <summary>Sends a goal of <paramref name="order"/>; <paramref name="feedback"/> sees each feedback's partial sequence.</summary>
    public Task<FibonacciDialectGoal> SendGoalAsync(int order, Action<int[]>? feedback = null) => send(order, feedback);

    /// <inheritdoc />
    public ValueTask DisposeAsync() => client.DisposeAsync();
}
