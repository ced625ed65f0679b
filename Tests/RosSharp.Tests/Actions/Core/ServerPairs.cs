namespace RosSharp.Tests.Actions.Core;

using System;
using System.Collections.Generic;
using System.Linq;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient.Actions.Core;
using Xunit;

/// <summary>
/// One (state, event) pair of a dialect's server table, driven through a server core: the pairs
/// come from the table itself, so a new edge or state is covered without touching the tests.
/// </summary>
internal static class ServerPairs
{
    public static IEnumerable<object[]> All<TState, TEvent>(ServerDialect<TState, TEvent> dialect)
        where TState : struct, Enum
        where TEvent : struct, Enum =>
        from state in ServerHarness<TState, TEvent>.States(dialect)
        from trigger in Enum.GetValues(typeof(TEvent)).Cast<TEvent>()
        select new object[] { state, trigger };

    /// <summary>
    /// Brings a goal to <paramref name="state"/> by the table, lets the status intervals run out,
    /// then applies <paramref name="trigger"/>: an allowed one reaches the table's state and
    /// publishes its result (terminal) and the status array (if the dialect has one); a refused
    /// one changes nothing and publishes nothing, even after the intervals run out.
    /// </summary>
    public static async Task DriveAsync<TState, TEvent>(ServerDialect<TState, TEvent> dialect, TState state, TEvent trigger)
        where TState : struct, Enum
        where TEvent : struct, Enum
    {
        IReadOnlyList<TEvent>? path = ServerHarness<TState, TEvent>.PathTo(dialect, state);
        Assert.True(path is not null, $"{state} is not reachable from {dialect.Initial}");
        await using var server = new ServerHarness<TState, TEvent>(dialect);
        ServerGoal<TState, TEvent> goal = await server.ArriveAsync("pair");
        foreach (TEvent step in path!)
        {
            Assert.True((await server.DecideAsync(goal, step)).Applied, $"{step} on the way to {state}");
        }

        Assert.Equal(state, goal.State);
        await server.SettleAsync();
        server.Wire.Clear();

        ServerCore<TState, TEvent>.Decision decision = await server.DecideAsync(goal, trigger, "the pair's text", "the pair's result");
        await server.SettleAsync();
        ServerHarness<TState, TEvent>.Publication[] published = server.Wire.Published.ToArray();

        if (dialect.Table.TryGetValue((state, trigger), out TState to))
        {
            Assert.True(decision.Applied);
            Assert.Equal(state, decision.From);
            Assert.Equal(to, decision.Reached);
            Assert.Equal(to, goal.State);
            Assert.Equal("the pair's text", goal.Text);
            bool terminal = dialect.IsTerminal(to);
            ServerHarness<TState, TEvent>.Publication[] results = published.Where(p => p.Kind == "result").ToArray();
            if (terminal)
            {
                ServerHarness<TState, TEvent>.Publication result = Assert.Single(results);
                Assert.Equal(to, result.StateOf("pair"));
                Assert.Equal("the pair's result", result.Payload);
                Assert.Equal(to, await goal.Completion.WaitAsync(ServerHarness<TState, TEvent>.Timeout));
            }
            else
            {
                Assert.Empty(results);
                Assert.False(goal.Completion.IsCompleted);
            }

            if (server.PublishesStatus)
            {
                // One array on the change, at once, listing the state reached — after the result, if any.
                ServerHarness<TState, TEvent>.Publication array = Assert.Single(published, p => p.Kind == "status");
                Assert.Equal(to, array.StateOf("pair"));
                Assert.Equal(published.Length - 1, Array.IndexOf(published, array));
            }
            else
            {
                Assert.Equal(terminal ? 1 : 0, published.Length);
            }
        }
        else
        {
            Assert.False(decision.Applied);
            Assert.Equal(state, decision.Reached);
            Assert.Equal(state, goal.State);
            Assert.Empty(published);
            Assert.Equal(dialect.IsTerminal(state), goal.Completion.IsCompleted);
        }
    }
}
