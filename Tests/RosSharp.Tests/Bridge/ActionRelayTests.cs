namespace RosSharp.Tests.Bridge;

extern alias ros2;

using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.Linq;
using System.Text.Json;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.Actions;
using ros2::RosSharp.RosBridgeClient.MessageTypes.ActionTutorialsInterfaces;
using Xunit;

[TestKind(Kind.Integration)]
public class ActionRelayTests : IClassFixture<BridgeFixture>
{
    private const string FibonacciType = "action_tutorials_interfaces/action/Fibonacci";

    // Fibonacci's shape under a name the bridge has no definition for: goals pass unchecked, as to a real server.
    private const string UnknownFibonacciType = "rossharp_test_actions/action/Fibonacci";
    private readonly BridgeFixture bridge;

    public ActionRelayTests(BridgeFixture bridge)
    {
        this.bridge = bridge;
    }

    [Theory]
    [InlineData(SerializerEnum.Microsoft)]
    [InlineData(SerializerEnum.Newtonsoft_JSON)]
    public async Task A_goal_reaches_the_advertiser_under_the_bridges_id_and_feedback_and_result_return_under_the_senders_id(SerializerEnum serializer)
    {
        string action = Names.Unique("/fibonacci");
        await using RawClient advertiser = await AdvertiseRawAsync(action);
        await using RosSocket sender = await BridgeClient.ConnectAsync(bridge.Uri, serializer);
        var feedback = new Inbox<int[]>();
        var results = new Inbox<ActionResultReceived<FibonacciResult>>();

        string goalId = sender.SendActionGoal<FibonacciGoal, FibonacciFeedback, FibonacciResult>(
            action, FibonacciType, new FibonacciGoal { order = 3 }, f => feedback.Add(f.partial_sequence), results.Add, feedback: true);
        JsonElement goal = await advertiser.ExpectAsync("send_action_goal");
        string bridgeId = goal.Str("id")!;
        await advertiser.SendAsync(new { op = "action_feedback", id = bridgeId, action, values = new { partial_sequence = new[] { 0, 1 } } });
        await advertiser.SendAsync(new { op = "action_result", id = bridgeId, action, values = new { sequence = new[] { 0, 1, 1, 2 } }, status = 4, result = true });

        Assert.Matches($"^action_goal:{action}:[0-9]+$", bridgeId);
        Assert.NotEqual(goalId, bridgeId);
        Assert.Equal(action, goal.Str("action"));
        Assert.Equal(FibonacciType, goal.Str("action_type"));
        Assert.True(goal.GetProperty("feedback").GetBoolean());
        Assert.Equal(3, goal.GetProperty("args").GetProperty("order").GetInt32());
        Assert.Equal(new[] { 0, 1 }, await feedback.NextAsync());
        ActionResultReceived<FibonacciResult> result = await results.NextAsync();
        Assert.Equal(goalId, result.GoalId);
        Assert.Equal(4, result.Status);
        Assert.True(result.Result);
        Assert.Equal(new[] { 0, 1, 1, 2 }, result.Values!.sequence);
    }

    [Fact]
    public async Task A_goal_without_args_reaches_the_advertiser_as_a_whole_goal_object()
    {
        // rosbridge hands an advertiser a whole goal, its fields at their defaults; roslibjs's
        // Action.advertise refuses one without args. The bridge knows Fibonacci's definition.
        string action = Names.Unique("/fibonacci");
        await using RawClient advertiser = await AdvertiseRawAsync(action);
        await using RawClient sender = await RawClient.ConnectAsync(bridge.Uri);

        await sender.SendAsync(new { op = "send_action_goal", id = "bare", action, action_type = FibonacciType });
        JsonElement goal = await advertiser.ExpectAsync("send_action_goal");

        Assert.Equal("""{"order":0}""", goal.GetProperty("args").GetRawText());
    }

    [Fact]
    public async Task A_goal_of_a_type_without_a_definition_and_without_args_reaches_the_advertiser_as_an_empty_object()
    {
        string action = Names.Unique("/unknown_action");
        await using RawClient advertiser = await RawClient.ConnectAsync(bridge.Uri);
        await advertiser.SendAsync(new { op = "advertise_action", action, type = UnknownFibonacciType });
        await advertiser.CaughtUpAsync();
        await using RawClient sender = await RawClient.ConnectAsync(bridge.Uri);

        await sender.SendAsync(new { op = "send_action_goal", id = "bare", action, action_type = UnknownFibonacciType });
        JsonElement goal = await advertiser.ExpectAsync("send_action_goal");

        Assert.Equal("{}", goal.GetProperty("args").GetRawText());
    }

    [Fact]
    public async Task A_cancel_reaches_the_advertiser_while_the_goal_runs_and_the_goal_ends_canceled()
    {
        // Better than the real ROS 2 bridge: it runs send_action_goal on the connection's only
        // inbound thread (unless send_action_goals_in_new_thread), so a cancel sent on that
        // connection is not even read until the goal has ended.
        string action = Names.Unique("/fibonacci");
        await using RosSocket advertiser = await BridgeClient.ConnectAsync(bridge.Uri);
        var canceled = new Inbox<string>();
        advertiser.AdvertiseAction<FibonacciGoal>(
            action,
            FibonacciType,
            goal => advertiser.SendActionFeedback(action, goal.GoalId, new FibonacciFeedback { partial_sequence = new[] { 0 } }),
            goalId =>
            {
                canceled.Add(goalId);
                advertiser.SendActionResult(action, goalId, new FibonacciResult(), 5, true);
            });
        await advertiser.CaughtUpAsync();
        await using RosSocket sender = await BridgeClient.ConnectAsync(bridge.Uri);
        var running = new Inbox<int[]>();
        var results = new Inbox<ActionResultReceived<FibonacciResult>>();
        string goalId = sender.SendActionGoal<FibonacciGoal, FibonacciFeedback, FibonacciResult>(
            action, FibonacciType, new FibonacciGoal { order = 10 }, f => running.Add(f.partial_sequence), results.Add);
        await running.NextAsync();

        sender.CancelActionGoal(action, goalId);

        Assert.StartsWith($"action_goal:{action}:", await canceled.NextAsync());
        ActionResultReceived<FibonacciResult> result = await results.NextAsync();
        Assert.Equal(goalId, result.GoalId);
        Assert.Equal(5, result.Status);
        Assert.True(result.Result);
    }

    [Fact]
    public async Task A_goal_to_an_action_nobody_advertises_ends_at_once_with_result_false_and_status_0()
    {
        // Better than the real ROS 2 bridge, which ignores wait_for_server failing and never
        // answers; this answer is in its error shape (send_action_goal.py _failure).
        string action = Names.Unique("/nobody");
        await using RosSocket sender = await BridgeClient.ConnectAsync(bridge.Uri);
        var results = new Inbox<ActionResultReceived<FibonacciResult>>();
        var clock = Stopwatch.StartNew();

        string goalId = sender.SendActionGoal<FibonacciGoal, FibonacciFeedback, FibonacciResult>(
            action, FibonacciType, new FibonacciGoal { order = 1 }, null, results.Add);
        ActionResultReceived<FibonacciResult> result = await results.NextAsync(TimeSpan.FromSeconds(1));

        Assert.True(clock.Elapsed < TimeSpan.FromSeconds(1));
        Assert.Equal(goalId, result.GoalId);
        Assert.Equal(0, result.Status);
        Assert.False(result.Result);
        Assert.Contains(action, result.Error);
    }

    [Fact]
    public async Task A_goal_whose_advertiser_disconnects_ends_within_a_second_as_aborted_with_result_false()
    {
        string action = Names.Unique("/fibonacci");
        RosSocket advertiser = await BridgeClient.ConnectAsync(bridge.Uri);
        var started = new Inbox<string>();
        advertiser.AdvertiseAction<FibonacciGoal>(action, FibonacciType, goal => started.Add(goal.GoalId), _ => { });
        await advertiser.CaughtUpAsync();
        await using RosSocket sender = await BridgeClient.ConnectAsync(bridge.Uri);
        var results = new Inbox<ActionResultReceived<FibonacciResult>>();
        string goalId = sender.SendActionGoal<FibonacciGoal, FibonacciFeedback, FibonacciResult>(
            action, FibonacciType, new FibonacciGoal { order = 5 }, null, results.Add);
        await started.NextAsync();

        await advertiser.DisposeAsync();
        ActionResultReceived<FibonacciResult> result = await results.NextAsync(TimeSpan.FromSeconds(1));

        Assert.Equal(goalId, result.GoalId);
        Assert.Equal(6, result.Status);
        Assert.False(result.Result);
        Assert.Contains("disconnected", result.Error);
    }

    [Fact]
    public async Task A_goal_whose_advertiser_unadvertises_ends_as_aborted_with_the_reason()
    {
        string action = Names.Unique("/fibonacci");
        await using RawClient advertiser = await AdvertiseRawAsync(action);
        await using RawClient sender = await RawClient.ConnectAsync(bridge.Uri);
        await SendRawGoalAsync(sender, advertiser, action, "g");

        await advertiser.SendAsync(new { op = "unadvertise_action", action });
        JsonElement result = await sender.ExpectAsync("action_result");

        Assert.Equal("g", result.Str("id"));
        Assert.Equal(6, result.GetProperty("status").GetInt32());
        Assert.False(result.GetProperty("result").GetBoolean());
        Assert.Contains("withdrawn", result.Str("values"));
    }

    [Fact]
    public async Task A_call_to_the_actions_cancel_goal_service_with_no_goal_named_cancels_every_goal_whoever_sent_it()
    {
        // What roslibjs's Action.cancelAllGoals sends: the ROS 2 service every action server offers.
        string action = Names.Unique("/fibonacci");
        await using RawClient advertiser = await AdvertiseRawAsync(action);
        await using RawClient first = await RawClient.ConnectAsync(bridge.Uri);
        await using RawClient second = await RawClient.ConnectAsync(bridge.Uri);
        string firstId = await SendRawGoalAsync(first, advertiser, action, "one");
        string secondId = await SendRawGoalAsync(second, advertiser, action, "two");
        await using RawClient caller = await RawClient.ConnectAsync(bridge.Uri);

        await caller.SendAsync(new { op = "call_service", id = "cancel-all", service = action + "/_action/cancel_goal", args = new { } });
        JsonElement answer = await caller.ExpectAsync("service_response");
        JsonElement[] cancels = { await advertiser.ExpectAsync("cancel_action_goal"), await advertiser.ExpectAsync("cancel_action_goal") };

        Assert.Equal(new[] { firstId, secondId }.Order(StringComparer.Ordinal), cancels.Select(c => c.Str("id")!).Order(StringComparer.Ordinal));
        Assert.Equal("cancel-all", answer.Str("id"));
        Assert.True(answer.GetProperty("result").GetBoolean());
        Assert.Equal(0, answer.GetProperty("values").GetProperty("return_code").GetInt32());
        JsonElement[] canceling = answer.GetProperty("values").GetProperty("goals_canceling").EnumerateArray().ToArray();
        Assert.Equal(2, canceling.Length);
        Assert.All(canceling, g => Assert.Equal(16, Convert.FromBase64String(g.GetProperty("goal_id").Str("uuid")!).Length));
    }

    [Theory]
    [InlineData("{}", 1)]
    [InlineData("{\"goal_info\":{\"goal_id\":{\"uuid\":[1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,16]},\"stamp\":{\"sec\":0,\"nanosec\":0}}}", 2)]
    [InlineData("{\"goal_info\":{\"stamp\":{\"sec\":1,\"nanosec\":0}}}", 1)]
    public async Task A_cancel_goal_call_that_selects_no_goal_cancels_nothing_and_says_why(string args, int returnCode)
    {
        string action = Names.Unique("/fibonacci");
        await using RawClient advertiser = await AdvertiseRawAsync(action);
        await using RawClient sender = await RawClient.ConnectAsync(bridge.Uri);
        if (args != "{}")
        {
            // A goal under way: accepted long after the stamp 1 s past 1970, and known by no ROS uuid.
            await SendRawGoalAsync(sender, advertiser, action, "running");
        }

        await sender.SendTextAsync($"{{\"op\":\"call_service\",\"id\":\"c\",\"service\":\"{action}/_action/cancel_goal\",\"args\":{args}}}");
        JsonElement answer = await sender.ExpectAsync("service_response");

        Assert.True(answer.GetProperty("result").GetBoolean());
        Assert.Equal(returnCode, answer.GetProperty("values").GetProperty("return_code").GetInt32());
        Assert.Empty(answer.GetProperty("values").GetProperty("goals_canceling").EnumerateArray());
        Assert.Empty(await advertiser.CaughtUpAsync());
    }

    [Fact]
    public async Task The_goals_of_a_sender_that_disconnects_are_cancelled_at_the_advertiser()
    {
        string action = Names.Unique("/fibonacci");
        await using RawClient advertiser = await AdvertiseRawAsync(action);
        RosSocket sender = await BridgeClient.ConnectAsync(bridge.Uri);
        sender.SendActionGoal<FibonacciGoal, FibonacciFeedback, FibonacciResult>(
            action, FibonacciType, new FibonacciGoal { order = 5 }, null, _ => { });
        string bridgeId = (await advertiser.ExpectAsync("send_action_goal")).Str("id")!;

        await sender.DisposeAsync();
        JsonElement cancel = await advertiser.ExpectAsync("cancel_action_goal");

        Assert.Equal(bridgeId, cancel.Str("id"));
        Assert.Equal(action, cancel.Str("action"));
        // The advertiser's late answer for the orphaned goal is absorbed without complaint.
        await advertiser.SendAsync(new { op = "action_result", id = bridgeId, action, values = new { sequence = Array.Empty<int>() }, status = 5, result = true });
        Assert.Empty(await advertiser.CaughtUpAsync());
    }

    [Fact]
    public async Task Two_clients_using_the_same_goal_id_each_get_their_own_result_and_cancel_only_their_own_goal()
    {
        string action = Names.Unique("/fibonacci");
        await using RawClient advertiser = await AdvertiseRawAsync(action);
        await using RawClient first = await RawClient.ConnectAsync(bridge.Uri);
        await using RawClient second = await RawClient.ConnectAsync(bridge.Uri);
        await first.SendAsync(new { op = "send_action_goal", id = "same", action, action_type = FibonacciType, args = new { order = 1 } });
        JsonElement firstGoal = await advertiser.ExpectAsync("send_action_goal");
        await second.SendAsync(new { op = "send_action_goal", id = "same", action, action_type = FibonacciType, args = new { order = 2 } });
        JsonElement secondGoal = await advertiser.ExpectAsync("send_action_goal");
        Assert.NotEqual(firstGoal.Str("id"), secondGoal.Str("id"));

        await second.SendAsync(new { op = "cancel_action_goal", id = "same", action });
        JsonElement cancel = await advertiser.ExpectAsync("cancel_action_goal");
        Assert.Equal(secondGoal.Str("id"), cancel.Str("id"));
        await advertiser.SendAsync(new { op = "action_result", id = secondGoal.Str("id"), action, values = new { sequence = new[] { 2 } }, status = 5, result = true });
        await advertiser.SendAsync(new { op = "action_result", id = firstGoal.Str("id"), action, values = new { sequence = new[] { 1 } }, status = 4, result = true });

        JsonElement firstResult = await first.ExpectAsync("action_result");
        JsonElement secondResult = await second.ExpectAsync("action_result");
        Assert.Equal("same", firstResult.Str("id"));
        Assert.Equal(4, firstResult.GetProperty("status").GetInt32());
        Assert.Equal(1, firstResult.GetProperty("values").GetProperty("sequence")[0].GetInt32());
        Assert.Equal("same", secondResult.Str("id"));
        Assert.Equal(5, secondResult.GetProperty("status").GetInt32());
        Assert.Equal(2, secondResult.GetProperty("values").GetProperty("sequence")[0].GetInt32());
    }

    [Fact]
    public async Task Feedback_reaches_only_a_sender_that_asked_for_it()
    {
        string action = Names.Unique("/fibonacci");
        await using RawClient advertiser = await AdvertiseRawAsync(action);
        await using RawClient sender = await RawClient.ConnectAsync(bridge.Uri);
        string bridgeId = await SendRawGoalAsync(sender, advertiser, action, "quiet");

        await advertiser.SendAsync(new { op = "action_feedback", id = bridgeId, action, values = new { partial_sequence = new[] { 0 } } });
        await advertiser.SendAsync(new { op = "action_result", id = bridgeId, action, values = new { sequence = new[] { 0, 1 } }, status = 4, result = true });

        Assert.Equal("quiet", (await sender.ExpectAsync("action_result")).Str("id"));
    }

    [Fact]
    public async Task A_goal_of_another_action_type_than_the_advertised_one_is_refused_at_once()
    {
        string action = Names.Unique("/fibonacci");
        await using RawClient advertiser = await AdvertiseRawAsync(action);
        await using RawClient sender = await RawClient.ConnectAsync(bridge.Uri);

        await sender.SendAsync(new { op = "send_action_goal", id = "wrong", action, action_type = "example_interfaces/action/Fibonacci" });
        JsonElement result = await sender.ExpectAsync("action_result");

        Assert.Equal("wrong", result.Str("id"));
        Assert.Equal(0, result.GetProperty("status").GetInt32());
        Assert.False(result.GetProperty("result").GetBoolean());
        Assert.Contains(FibonacciType, result.Str("values"));
        Assert.Empty(await advertiser.CaughtUpAsync());
    }

    [Fact]
    public async Task A_goal_our_advertiser_cannot_decode_ends_aborted_for_its_sender_at_once()
    {
        string action = Names.Unique("/fibonacci");
        await using RosSocket advertiser = await BridgeClient.ConnectAsync(bridge.Uri);
        var started = new Inbox<string>();
        // A type the bridge has no definition for, so the goal passes it unchecked (a known one is refused there).
        advertiser.AdvertiseAction<FibonacciGoal>(action, UnknownFibonacciType, goal => started.Add(goal.GoalId), _ => { });
        await advertiser.CaughtUpAsync();
        await using RawClient sender = await RawClient.ConnectAsync(bridge.Uri);

        await sender.SendAsync(new { op = "send_action_goal", id = "odd", action, action_type = UnknownFibonacciType, args = new { order = "seven" } });
        JsonElement result = await sender.ExpectAsync("action_result", TimeSpan.FromSeconds(1));

        // Our advertiser answered result:false without values, which the bridge ends as rosbridge does.
        Assert.Equal($"{{\"op\":\"action_result\",\"id\":\"odd\",\"action\":\"{action}\",\"values\":{{}},\"status\":6,\"result\":true}}", result.GetRawText());
        Assert.False(started.TryTake(out _));
    }

    // What the real ROS 2 bridge's client sees (send_action_goal.py _success): every end that
    // came through rclpy as result:true with a result object. action_result.py turns result:false
    // into handle_abort (status 6, an empty result, the values ignored); for result:true any
    // status but 4 and 5 ends in goal.abort(), and so does 5 when no cancel was asked for (rclpy
    // refuses CANCELED from EXECUTING and aborts a goal left active). rosbridge's empty result has every field at its
    // default ({"sequence":[]}); this bridge knows no message definitions, so its empty result is {}.
    [Theory]
    [InlineData("""{"status":6,"result":false}""", 6, "{}")]
    [InlineData("""{"values":{"sequence":[0,1]},"status":6,"result":false}""", 6, "{}")]
    [InlineData("""{"values":{"sequence":[0,1]},"status":6,"result":true}""", 6, """{"sequence":[0,1]}""")]
    [InlineData("""{"values":{"sequence":[0,1]},"status":2,"result":true}""", 6, """{"sequence":[0,1]}""")]
    [InlineData("""{"values":{"sequence":[0,1,1]},"status":4,"result":true}""", 4, """{"sequence":[0,1,1]}""")]
    [InlineData("""{"values":{"sequence":[0]},"status":5,"result":true}""", 6, """{"sequence":[0]}""")]
    public async Task An_advertisers_end_reaches_the_client_as_rosbridge_delivers_it_result_true_with_a_result_object(string answer, int status, string values)
    {
        (string action, _, JsonElement result, List<JsonElement> toAdvertiser) = await AnswerRawGoalAsync(answer);

        Assert.Equal($"{{\"op\":\"action_result\",\"id\":\"g\",\"action\":\"{action}\",\"values\":{values},\"status\":{status},\"result\":true}}", result.GetRawText());
        Assert.Empty(toAdvertiser);
    }

    // The real ROS 2 bridge drops these without a word (basic_type_check raises; message["values"]
    // raises without values), and the goal never ends for its client. Ours tells the advertiser
    // which field was wrong and ends the goal for the client as an abort, in rosbridge's shape.
    [Theory]
    [InlineData("""{"values":"it broke","status":6,"result":false}""", "is a string (\"it broke\")")]
    [InlineData("""{"values":[0,1],"status":4,"result":true}""", "is an array")]
    [InlineData("""{"values":null,"status":4,"result":true}""", "is null")]
    [InlineData("""{"status":4,"result":true}""", "is missing")]
    public async Task An_answer_rosbridge_would_drop_is_refused_naming_values_and_the_goal_ends_aborted_for_the_client(string answer, string problem)
    {
        (string action, string bridgeId, JsonElement result, List<JsonElement> toAdvertiser) = await AnswerRawGoalAsync(answer);
        JsonElement status = Assert.Single(toAdvertiser);

        Assert.Equal($"{{\"op\":\"action_result\",\"id\":\"g\",\"action\":\"{action}\",\"values\":{{}},\"status\":6,\"result\":true}}", result.GetRawText());
        Assert.Equal("status", status.Str("op"));
        Assert.Equal("error", status.Str("level"));
        Assert.Contains($"action_result: the field 'values' {problem}", status.Str("msg"), StringComparison.Ordinal);
        Assert.Contains(bridgeId, status.Str("msg"), StringComparison.Ordinal);
    }

    /// <summary>
    /// Relays a goal from a raw sender to a raw advertiser, which answers with the action_result
    /// fields in <paramref name="answer"/> (a JSON object); returns what the sender received and
    /// everything the bridge sent the advertiser in reply.
    /// </summary>
    private async Task<(string Action, string BridgeId, JsonElement Result, List<JsonElement> ToAdvertiser)> AnswerRawGoalAsync(string answer)
    {
        string action = Names.Unique("/fibonacci");
        await using RawClient advertiser = await AdvertiseRawAsync(action);
        await using RawClient sender = await RawClient.ConnectAsync(bridge.Uri);
        string bridgeId = await SendRawGoalAsync(sender, advertiser, action, "g");

        await advertiser.SendTextAsync($"{{\"op\":\"action_result\",\"id\":\"{bridgeId}\",\"action\":\"{action}\",{answer[1..]}");
        JsonElement result = await sender.ExpectAsync("action_result");
        return (action, bridgeId, result, await advertiser.CaughtUpAsync());
    }

    private async Task<RawClient> AdvertiseRawAsync(string action)
    {
        RawClient advertiser = await RawClient.ConnectAsync(bridge.Uri);
        await advertiser.SendAsync(new { op = "advertise_action", action, type = FibonacciType });
        Assert.Empty(await advertiser.CaughtUpAsync());
        return advertiser;
    }

    /// <summary>Sends a goal from a raw client (without feedback) and returns the bridge's id for it, as the advertiser sees it.</summary>
    private static async Task<string> SendRawGoalAsync(RawClient sender, RawClient advertiser, string action, string id)
    {
        await sender.SendAsync(new { op = "send_action_goal", id, action, action_type = FibonacciType, args = new { order = 2 } });
        return (await advertiser.ExpectAsync("send_action_goal")).Str("id")!;
    }
}
