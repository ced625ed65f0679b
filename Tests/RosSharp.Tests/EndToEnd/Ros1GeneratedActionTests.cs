namespace RosSharp.Tests.EndToEnd;

using System;
using System.Collections.Concurrent;
using System.Linq;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient.Actions.Ros1;
using RosSharp.RosBridgeClient.MessageTypes.Geometry;
using RosSharp.RosBridgeClient.MessageTypes.Moveit;
using RosSharp.RosBridgeClient.MessageTypes.Nav;
using RosSharp.RosBridgeClient.MessageTypes.Std;
using RosSharp.RosBridgeClient.MessageTypes.Trajectory;
using RosSharp.RosBridgeClient.Serializers;
using RosSharp.Tests.Support;
using Xunit;
using RosSharp.RosBridgeClient.Actionlib;

// ROS 1 actions other than Fibonacci, known here only from their vendored .action files, over
// actionlib's topics through the embedded bridge with the async faces: nav_msgs/GetMap (a result
// of nested messages, ROS 1 time, int8 cells) and moveit_msgs/ExecuteTrajectory (a goal with
// durations, string feedback).
[TestKind(Kind.Integration)]
public class Ros1GeneratedActionTests
{
    private static readonly TimeSpan Limit = TimeSpan.FromSeconds(10);

    [Theory]
    [MemberData(nameof(SerializerCases.Names), MemberType = typeof(SerializerCases))]
    public async Task GetMap_returns_the_whole_occupancy_grid_intact(string serverSerializer)
    {
        await using var session = await BridgeSession.StartAsync();
        string name = BridgeSession.UniqueName("static_map");
        await using var server = new ActionServer<GetMapGoal, GetMapFeedback, GetMapResult>(
            await session.ConnectAsync(SerializerCases.ByName(serverSerializer)),
            name,
            _ => Task.FromResult(new GetMapResult { map = Map() }));
        server.Start();
        Assert.Equal("nav_msgs/GetMapAction", server.ActionType);
        await using var client = new ActionClient<GetMapGoal, GetMapFeedback, GetMapResult>(await session.ConnectAsync(SerializerCases.Other(serverSerializer)), name);
        Assert.True(await client.WaitForServerAsync(Limit), "the action server never published its status");

        GoalResult<GetMapResult> result = await client.SendGoal(new GetMapGoal()).GetResultAsync(Limit);

        Assert.Equal(ActionStatus.SUCCEEDED, result.Status);
        OccupancyGrid map = result.Result!.map;
        Assert.Equal("map", map.header.frame_id);
        Assert.Equal(1_766_224_800u, map.header.stamp.secs);
        Assert.Equal(250_000_000u, map.header.stamp.nsecs);
        Assert.Equal(1_766_220_000u, map.info.map_load_time.secs);
        Assert.Equal(999_999_999u, map.info.map_load_time.nsecs);
        Assert.Equal(0.05f, map.info.resolution);
        Assert.Equal(4u, map.info.width);
        Assert.Equal(3u, map.info.height);
        Assert.Equal(-10.0, map.info.origin.position.x);
        Assert.Equal(-7.5, map.info.origin.position.y);
        Assert.Equal(1.0, map.info.origin.orientation.w);
        Assert.Equal(Map().data, map.data);
        Assert.Empty(session.BridgeErrors);
    }

    [Fact]
    public async Task ExecuteTrajectory_carries_the_trajectory_to_the_server_and_its_states_back()
    {
        await using var session = await BridgeSession.StartAsync();
        string name = BridgeSession.UniqueName("execute_trajectory");
        var received = new TaskCompletionSource<ExecuteTrajectoryGoal>(TaskCreationOptions.RunContinuationsAsynchronously);
        await using var server = new ActionServer<ExecuteTrajectoryGoal, ExecuteTrajectoryFeedback, ExecuteTrajectoryResult>(
            await session.ConnectAsync(),
            name,
            goal =>
            {
                received.TrySetResult(goal.Goal);
                // One feedback per point, naming the joint and when it is due, from what arrived.
                JointTrajectory trajectory = goal.Goal.trajectory.joint_trajectory;
                foreach (JointTrajectoryPoint point in trajectory.points)
                {
                    goal.PublishFeedback(new ExecuteTrajectoryFeedback { state = $"{trajectory.joint_names[0]} at {point.time_from_start.secs}.{point.time_from_start.nsecs:D9} s" });
                }

                return Task.FromResult(new ExecuteTrajectoryResult { error_code = new MoveItErrorCodes { val = MoveItErrorCodes.SUCCESS } });
            });
        server.Start();
        await using var client = new ActionClient<ExecuteTrajectoryGoal, ExecuteTrajectoryFeedback, ExecuteTrajectoryResult>(await session.ConnectAsync(NewtonsoftSerializer.Instance), name);
        Assert.True(await client.WaitForServerAsync(Limit), "the action server never published its status");

        var states = new ConcurrentQueue<string>();
        GoalHandle<ExecuteTrajectoryFeedback, ExecuteTrajectoryResult> goal = client.SendGoal(new ExecuteTrajectoryGoal { trajectory = Trajectory() }, f => states.Enqueue(f.state));
        GoalResult<ExecuteTrajectoryResult> result = await goal.GetResultAsync(Limit);

        Assert.Equal(ActionStatus.SUCCEEDED, result.Status);
        Assert.Equal(MoveItErrorCodes.SUCCESS, result.Result!.error_code.val);
        Assert.Equal(new[] { "shoulder_pan_joint at 0.500000000 s", "shoulder_pan_joint at 2.000000001 s" }, states.ToArray());
        JointTrajectory arrived = (await received.Task.WaitAsync(Limit)).trajectory.joint_trajectory;
        Assert.Equal("base_link", arrived.header.frame_id);
        Assert.Equal(7u, arrived.header.seq);
        Assert.Equal(1_766_224_800u, arrived.header.stamp.secs);
        Assert.Equal(new[] { "shoulder_pan_joint", "elbow_joint" }, arrived.joint_names);
        Assert.Equal(2, arrived.points.Length);
        Assert.Equal(new[] { 0.25, -1.5 }, arrived.points[1].positions);
        Assert.Equal(new[] { 0.0, 0.125 }, arrived.points[1].velocities);
        Assert.Empty(arrived.points[1].effort);
        Assert.Equal(2, arrived.points[1].time_from_start.secs);
        Assert.Equal(1, arrived.points[1].time_from_start.nsecs);
        Assert.Empty(session.BridgeErrors);
    }

    private static OccupancyGrid Map() => new()
    {
        header = new Header { seq = 3, stamp = new Time { secs = 1_766_224_800, nsecs = 250_000_000 }, frame_id = "map" },
        info = new MapMetaData
        {
            map_load_time = new Time { secs = 1_766_220_000, nsecs = 999_999_999 },
            resolution = 0.05f,
            width = 4,
            height = 3,
            origin = new Pose { position = new Point { x = -10.0, y = -7.5, z = 0 }, orientation = new Quaternion { w = 1.0 } },
        },
        // Unknown (-1), free (0), occupied (100) and one in between: int8 is signed on the wire.
        data = new sbyte[] { -1, -1, 0, 0, 0, 100, 100, 55, -1, 0, 100, -1 },
    };

    private static RobotTrajectory Trajectory() => new()
    {
        joint_trajectory = new JointTrajectory
        {
            header = new Header { seq = 7, stamp = new Time { secs = 1_766_224_800, nsecs = 1 }, frame_id = "base_link" },
            joint_names = new[] { "shoulder_pan_joint", "elbow_joint" },
            points = new[]
            {
                new JointTrajectoryPoint { positions = new[] { 0.0, 0.0 }, velocities = new[] { 0.0, 0.0 }, time_from_start = new Duration { secs = 0, nsecs = 500_000_000 } },
                new JointTrajectoryPoint { positions = new[] { 0.25, -1.5 }, velocities = new[] { 0.0, 0.125 }, time_from_start = new Duration { secs = 2, nsecs = 1 } },
            },
        },
    };
}
