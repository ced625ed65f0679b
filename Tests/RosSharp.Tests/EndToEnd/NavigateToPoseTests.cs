namespace RosSharp.Tests.EndToEnd;

extern alias ros2;

using System;
using System.Collections.Concurrent;
using System.Linq;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient;
using ros2::RosSharp.RosBridgeClient.Actions.Ros2;
using ros2::RosSharp.RosBridgeClient.MessageTypes.BuiltinInterfaces;
using ros2::RosSharp.RosBridgeClient.MessageTypes.Geometry;
using ros2::RosSharp.RosBridgeClient.MessageTypes.Nav2;
using ros2::RosSharp.RosBridgeClient.MessageTypes.Std;
using RosSharp.Tests.Support;
using Xunit;
using ros2::RosSharp.RosBridgeClient.Actionlib;
using Ros2Action = ros2::RosSharp.RosBridgeClient.MessageTypes.Action;

// nav2_msgs/action/NavigateToPose, known here only from its vendored .action file: goals with a
// nested PoseStamped through the embedded bridge, between the generated classes on both ends.
// Fibonacci carries int arrays only; this carries headers, builtin_interfaces/Time and Duration,
// float64 and float32, int16 and a string full of characters JSON must escape.
[TestKind(Kind.Integration)]
public class NavigateToPoseTests
{
    private static readonly TimeSpan Limit = TimeSpan.FromSeconds(10);

    // A behaviour tree as nav2 users pass it inline: quotes, angle brackets, a newline, a tab and non-ASCII.
    private const string BehaviorTree = "<root main_tree_to_execute=\"MainTree\">\n\t<BehaviorTree ID=\"MainTree\"><Wait wait_duration=\"1\"/></BehaviorTree>\n</root> <!-- süd -->";

    [Theory]
    [MemberData(nameof(SerializerCases.Names), MemberType = typeof(SerializerCases))]
    public async Task A_goal_with_a_nested_pose_gets_its_feedback_and_result_intact(string serverSerializer)
    {
        await using var session = await BridgeSession.StartAsync();
        string name = BridgeSession.UniqueName("navigate_to_pose");
        var received = new TaskCompletionSource<NavigateToPoseGoal>(TaskCreationOptions.RunContinuationsAsynchronously);
        await using var server = new ActionServer<NavigateToPoseGoal, NavigateToPoseFeedback, NavigateToPoseResult>(
            await session.ConnectAsync(SerializerCases.ByName(serverSerializer)),
            name,
            goal =>
            {
                received.TrySetResult(goal.Goal);
                // Each feedback echoes the goal's pose, so the client's checks cover the way there and back.
                for (short step = 1; step <= 3; step++)
                {
                    goal.PublishFeedback(FeedbackFor(goal.Goal, step));
                }

                return Task.FromResult(new NavigateToPoseResult());
            });
        await server.StartAsync();
        Assert.Equal("nav2_msgs/action/NavigateToPose", server.ActionType);
        var client = new ActionClient<NavigateToPoseGoal, NavigateToPoseFeedback, NavigateToPoseResult>(await session.ConnectAsync(SerializerCases.Other(serverSerializer)), name);

        var feedback = new ConcurrentQueue<NavigateToPoseFeedback>();
        GoalHandle<NavigateToPoseFeedback, NavigateToPoseResult> handle = await client.SendGoalAsync(Goal(), feedback.Enqueue);
        GoalResult<NavigateToPoseResult> result = await handle.GetResultAsync(Limit);

        Assert.Equal(ActionStatus.STATUS_SUCCEEDED, result.Status);
        Assert.Null(result.Error);
        Assert.NotNull(result.Result!.result);
        AssertGoal(await received.Task.WaitAsync(Limit));
        NavigateToPoseFeedback[] seen = feedback.ToArray();
        Assert.Equal(new short[] { 1, 2, 3 }, seen.Select(f => f.number_of_recoveries).ToArray());
        foreach (NavigateToPoseFeedback one in seen)
        {
            AssertFeedback(one, one.number_of_recoveries);
        }

        Assert.Empty(session.BridgeErrors);
    }

    [Fact]
    public async Task The_reference_faces_take_the_generated_wrappers_and_fill_them_from_one_goal()
    {
        await using var session = await BridgeSession.StartAsync();
        string name = BridgeSession.UniqueName("navigate_to_pose");
        RosSocket serverSocket = await session.ConnectAsync();
        var server = new NavigateToPoseReferenceServer(name, serverSocket);
        server.Initialize();
        // A client's goal must not overtake the advertisement on its way through the bridge.
        await serverSocket.PingAsync();
        var client = new NavigateToPoseReferenceClient(name, await session.ConnectAsync());

        client.SetActionGoal(Goal());
        client.SendGoal();
        await client.Ended.Task.WaitAsync(Limit);

        AssertGoal(await server.Received.Task.WaitAsync(Limit));
        Assert.True(client.lastResultSuccess);
        Assert.Null(client.lastResultError);
        Assert.Equal((sbyte)ActionStatus.STATUS_SUCCEEDED, client.goalStatus.status);
        Assert.Equal(client.GoalId, client.Action.action_result.id);
        Assert.Equal(name, client.Action.action_result.action);
        Assert.Equal((sbyte)ActionStatus.STATUS_SUCCEEDED, client.Action.action_result.status);
        Assert.NotNull(client.Action.action_result.values.result);
        NavigateToPoseFeedback feedback = Assert.Single(client.Feedback);
        AssertFeedback(feedback, 4);
        Assert.Equal(client.GoalId, client.Action.action_feedback.id);
        Assert.Equal("nav2_msgs/action/NavigateToPose", Message.GetRosMessageName<NavigateToPoseAction>());
    }

    private static NavigateToPoseGoal Goal() => new()
    {
        pose = new PoseStamped
        {
            header = new Header { stamp = new Time { sec = 1_766_224_800, nanosec = 123_456_789 }, frame_id = "map" },
            pose = new Pose
            {
                position = new Point { x = 12.5, y = -3.25, z = 0.1 },
                orientation = new Quaternion { x = 0, y = 0, z = 0.7071067811865476, w = 0.7071067811865476 },
            },
        },
        behavior_tree = BehaviorTree,
    };

    // The robot halfway there on step n: its own frame and stamp, the goal's orientation, and the
    // numbers growing with the step so that feedback out of order or mixed up shows.
    private static NavigateToPoseFeedback FeedbackFor(NavigateToPoseGoal goal, short step) => new()
    {
        current_pose = new PoseStamped
        {
            header = new Header { stamp = new Time { sec = goal.pose.header.stamp.sec + step, nanosec = 999_999_999 }, frame_id = goal.pose.header.frame_id + "/base_link" },
            pose = new Pose
            {
                position = new Point { x = goal.pose.pose.position.x / 2, y = goal.pose.pose.position.y * step, z = 0 },
                orientation = goal.pose.pose.orientation,
            },
        },
        navigation_time = new Duration { sec = step * 10, nanosec = 500_000_000 },
        estimated_time_remaining = new Duration { sec = -1, nanosec = 1 },
        number_of_recoveries = step,
        distance_remaining = 7.75f / step,
    };

    private static void AssertGoal(NavigateToPoseGoal goal)
    {
        Assert.Equal("map", goal.pose.header.frame_id);
        Assert.Equal(1_766_224_800, goal.pose.header.stamp.sec);
        Assert.Equal(123_456_789u, goal.pose.header.stamp.nanosec);
        Assert.Equal(12.5, goal.pose.pose.position.x);
        Assert.Equal(-3.25, goal.pose.pose.position.y);
        Assert.Equal(0.1, goal.pose.pose.position.z);
        Assert.Equal(0.7071067811865476, goal.pose.pose.orientation.z);
        Assert.Equal(0.7071067811865476, goal.pose.pose.orientation.w);
        Assert.Equal(BehaviorTree, goal.behavior_tree);
    }

    private static void AssertFeedback(NavigateToPoseFeedback feedback, short step)
    {
        Assert.Equal("map/base_link", feedback.current_pose.header.frame_id);
        Assert.Equal(1_766_224_800 + step, feedback.current_pose.header.stamp.sec);
        Assert.Equal(999_999_999u, feedback.current_pose.header.stamp.nanosec);
        Assert.Equal(6.25, feedback.current_pose.pose.position.x);
        Assert.Equal(-3.25 * step, feedback.current_pose.pose.position.y);
        Assert.Equal(0.7071067811865476, feedback.current_pose.pose.orientation.z);
        Assert.Equal(0.7071067811865476, feedback.current_pose.pose.orientation.w);
        Assert.Equal(step * 10, feedback.navigation_time.sec);
        Assert.Equal(500_000_000u, feedback.navigation_time.nanosec);
        Assert.Equal(-1, feedback.estimated_time_remaining.sec);
        Assert.Equal(1u, feedback.estimated_time_remaining.nanosec);
        Assert.Equal(step, feedback.number_of_recoveries);
        Assert.Equal(7.75f / step, feedback.distance_remaining);
    }

    // ROS#'s shape of a server: the hooks of the reference face over the generated wrappers,
    // the work off the hook's queue as ROS#'s servers do it.
    private sealed class NavigateToPoseReferenceServer
        : ActionServer<NavigateToPoseAction, NavigateToPoseActionGoal, NavigateToPoseActionResult, NavigateToPoseActionFeedback, NavigateToPoseGoal, NavigateToPoseResult, NavigateToPoseFeedback>
    {
        public NavigateToPoseReferenceServer(string actionName, RosSocket rosSocket)
        {
            this.actionName = actionName;
            this.rosSocket = rosSocket;
            log = _ => { };
            action = new NavigateToPoseAction();
        }

        public TaskCompletionSource<NavigateToPoseGoal> Received { get; } = new(TaskCreationOptions.RunContinuationsAsynchronously);

        protected override void OnGoalReceived()
        {
            Received.TrySetResult(action.action_goal.args);
            SetExecuting();
        }

        protected override void OnGoalExecuting()
        {
            NavigateToPoseGoal goal = action.action_goal.args;
            _ = Task.Run(() =>
            {
                action.action_feedback.values = FeedbackFor(goal, 4);
                PublishFeedback();
                SetSucceeded();
            });
        }

        protected override void OnGoalCanceling()
        {
        }

        protected override void OnGoalSucceeded()
        {
        }

        protected override void OnGoalAborted()
        {
        }

        protected override void OnGoalCanceled()
        {
        }
    }

    // ROS#'s shape of a client: a subclass of the reference face over the generated wrappers,
    // as a ROS# user writes one for an action of their own.
    private sealed class NavigateToPoseReferenceClient
        : ActionClient<NavigateToPoseAction, NavigateToPoseActionGoal, NavigateToPoseActionResult, NavigateToPoseActionFeedback, NavigateToPoseGoal, NavigateToPoseResult, NavigateToPoseFeedback>
    {
        public NavigateToPoseReferenceClient(string actionName, RosSocket rosSocket)
        {
            this.actionName = actionName;
            this.rosSocket = rosSocket;
            action = new NavigateToPoseAction();
            goalStatus = new Ros2Action.GoalStatus();
        }

        public NavigateToPoseAction Action => action;

        public ConcurrentQueue<NavigateToPoseFeedback> Feedback { get; } = new();

        public TaskCompletionSource<bool> Ended { get; } = new(TaskCreationOptions.RunContinuationsAsynchronously);

        public override void SetActionGoal(NavigateToPoseGoal goal, bool feedback = true, int fragmentSize = int.MaxValue, string compression = "none")
        {
            action.action_goal.action = actionName;
            action.action_goal.args = goal;
            action.action_goal.feedback = feedback;
            action.action_goal.fragment_size = fragmentSize;
            action.action_goal.compression = compression;
        }

        public override NavigateToPoseActionGoal GetActionGoal() => action.action_goal;

        protected override void OnStatusUpdated()
        {
        }

        protected override void OnFeedbackReceived() => Feedback.Enqueue(action.action_feedback.values);

        protected override void OnResultReceived() => Ended.TrySetResult(true);
    }
}
