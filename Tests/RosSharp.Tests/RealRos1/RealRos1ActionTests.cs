namespace RosSharp.Tests.RealRos1;

using System;
using System.Collections.Concurrent;
using System.Linq;
using System.Threading;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.Actions.Ros1;
using RosSharp.RosBridgeClient.MessageTypes.Actionlib;
using RosSharp.RosBridgeClient.MessageTypes.ActionlibTutorials;
using RosSharp.Samples.Fibonacci;
using RosSharp.Tests.Support;
using RosSharp.Tests.Support.Ros1;
using Xunit;
using Xunit.Abstractions;
using RosSharp.RosBridgeClient.Actionlib;
using FibonacciActionClient = RosSharp.Samples.Fibonacci.Ros1.FibonacciActionClient;
using FibonacciActionServer = RosSharp.Samples.Fibonacci.Ros1.FibonacciActionServer;

// ROS 1 actions through the real rosbridge_server, each side against real actionlib: our clients
// against the rig's SimpleActionServer at /fibonacci, and the rig's SimpleActionClient against our
// server under a name of its own.
[TestKind(Kind.RealRos)]
public class RealRos1ActionTests
{
    /// <summary>The real actionlib server the rig starts.</summary>
    private const string RealServer = "/fibonacci";
    private static readonly TimeSpan Limit = TimeSpan.FromSeconds(20);
    private readonly ITestOutputHelper output;

    public RealRos1ActionTests(ITestOutputHelper output) => this.output = output;

    [RealRos1Fact]
    public async Task Our_client_gets_the_sequence_and_every_feedback_from_a_real_actionlib_server()
    {
        await using RosSocket socket = await RealRos1.ConnectAsync(output);
        await using var client = new ActionClient<FibonacciGoal, FibonacciFeedback, FibonacciResult>(socket, RealServer);
        Assert.True(await client.WaitForServerAsync(Limit), $"the real server {RealServer} never published its status");
        var feedback = new ConcurrentQueue<int[]>();

        GoalResult<FibonacciResult> result = await client.SendGoal(new FibonacciGoal { order = 6 }, f => feedback.Enqueue(f.sequence)).GetResultAsync(Limit);

        Assert.Equal(ActionStatus.SUCCEEDED, result.Status);
        Assert.Equal(FibonacciSequence.Of(6), result.Result!.sequence);
        Assert.Equal(Enumerable.Range(2, 6).ToArray(), feedback.Select(f => f.Length).ToArray());
    }

    [RealRos1Fact]
    public async Task Our_cancel_preempts_a_real_actionlib_goal_with_its_partial_sequence()
    {
        await using RosSocket socket = await RealRos1.ConnectAsync(output);
        await using var client = new ActionClient<FibonacciGoal, FibonacciFeedback, FibonacciResult>(socket, RealServer);
        Assert.True(await client.WaitForServerAsync(Limit));

        await FibonacciActions.CancelAfterThirdFeedbackEndsPreemptedAsync(client, Limit);
    }

    [RealRos1Fact]
    public async Task The_reference_face_client_succeeds_against_a_real_actionlib_server()
    {
        await using RosSocket socket = await RealRos1.ConnectAsync(output);
        var lines = new ConcurrentQueue<string>();
        var client = new FibonacciActionClient(RealServer, socket, lines.Enqueue) { fibonacciOrder = 5 };
        client.Initialize();

        client.SendGoal();
        FibonacciOutcome outcome = await client.Outcome.WaitAsync(Limit);

        Assert.True(outcome.Succeeded, string.Join("\n", lines));
        Assert.Equal("0,1,1,2,3,5", client.GetResultString());
        Assert.Equal(client.GoalId, client.goalStatus.goal_id.id);
    }

    [RealRos1Fact]
    public async Task Waiting_for_a_server_nobody_runs_answers_false_at_the_timeout()
    {
        await using RosSocket socket = await RealRos1.ConnectAsync(output);
        await using var client = new ActionClient<FibonacciGoal, FibonacciFeedback, FibonacciResult>(socket, UniqueName.For("/rossharp_nobody"));

        Assert.False(await client.WaitForServerAsync(TimeSpan.FromSeconds(2)));
    }

    [RealRos1Theory(needsRig: true)]
    [InlineData(5, null, "SUCCEEDED")]
    [InlineData(30, 0.5, "PREEMPTED")]
    public async Task A_real_actionlib_client_runs_a_goal_on_our_server(int order, double? cancelAfterSeconds, string state)
    {
        string name = UniqueName.For("/rossharp_fibonacci_net");
        await using RosSocket socket = await RealRos1.ConnectAsync(output);
        var server = new FibonacciActionServer(name, socket, output.WriteLine) { StepDelay = TimeSpan.FromMilliseconds(100) };
        server.Initialize();

        string[] arguments = cancelAfterSeconds is double after
            ? new[] { RealRos1.RigScript!, "client", name, $"{order}", $"{after}" }
            : new[] { RealRos1.RigScript!, "client", name, $"{order}" };
        (int exit, string stdout, string stderr) = await ChildProcess.RunToEndAsync("bash", arguments, TimeSpan.FromSeconds(45));
        output.WriteLine(stdout);
        output.WriteLine(stderr);

        Assert.Equal(0, exit);
        Assert.Contains($"state {state}", stdout, StringComparison.Ordinal);
        string result = stdout.Split('\n').Single(line => line.StartsWith("result ", StringComparison.Ordinal));
        int[] sequence = result["result [".Length..^1].Split(", ").Select(int.Parse).ToArray();
        Assert.Equal(FibonacciSequence.Of(sequence.Length - 1), sequence);
        if (cancelAfterSeconds is null)
        {
            Assert.Equal(order + 1, sequence.Length);
        }
    }
}
