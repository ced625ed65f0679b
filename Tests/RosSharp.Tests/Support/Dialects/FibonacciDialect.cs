namespace RosSharp.Tests.Support.Dialects;

using System;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient;

/// <summary>
/// One ROS generation's Fibonacci action, as the end-to-end tests that are the same for both
/// drive it: ROS#'s reference-face server from the Samples and a client of the async face. What
/// the generations do differently stays visible here, as the status a case ends with and how long
/// the client takes to notice a lost server, so that a shared test body still says it.
/// </summary>
public abstract class FibonacciDialect
{
    private readonly string name;

    /// <summary>A dialect called <paramref name="name"/>, whose goals end with the statuses given, by its <c>ActionStatus</c> names.</summary>
    protected FibonacciDialect(string name, string succeeded, string canceledWhileRunning, string serverGone, TimeSpan serverGoneNoticedWithin)
    {
        this.name = name;
        Succeeded = succeeded;
        CanceledWhileRunning = canceledWhileRunning;
        ServerGone = serverGone;
        ServerGoneNoticedWithin = serverGoneNoticedWithin;
    }

    /// <summary>The dialect a test's <c>[InlineData]</c> names: <c>ros1</c> or <c>ros2</c>.</summary>
    public static FibonacciDialect Of(string name) => name switch
    {
        "ros1" => Ros1FibonacciDialect.Instance,
        "ros2" => Ros2FibonacciDialect.Instance,
        _ => throw new ArgumentOutOfRangeException(nameof(name), name, "expected ros1 or ros2"),
    };

    /// <summary>The terminal status of a goal that succeeded: <c>SUCCEEDED</c> or <c>STATUS_SUCCEEDED</c>.</summary>
    public string Succeeded { get; }

    /// <summary>
    /// The terminal status of a goal canceled while it ran: actionlib's SimpleActionServer (and ours)
    /// ends it <c>PREEMPTED</c>; ROS 2 ends it <c>STATUS_CANCELED</c>.
    /// </summary>
    public string CanceledWhileRunning { get; }

    /// <summary>
    /// The terminal status of a goal whose server went away: ROS 1 clients call it <c>LOST</c>;
    /// the ROS 2 bridge aborts it (<c>STATUS_ABORTED</c>): rosbridge's advertise_action, unadvertised
    /// as the advertiser's connection closes, aborts the goals under way in its graceful_shutdown.
    /// </summary>
    public string ServerGone { get; }

    /// <summary>
    /// How long the client may take to notice its server went away: ROS 1 has no goodbye and learns
    /// from the status array going silent for five server timeouts (5 s by default); the ROS 2 bridge
    /// aborts the goal as the advertiser's connection closes.
    /// </summary>
    public TimeSpan ServerGoneNoticedWithin { get; }

    /// <summary>The name a test's <c>[InlineData]</c> gives it.</summary>
    public override string ToString() => name;

    /// <summary>Starts the Samples' reference-face Fibonacci server for <paramref name="name"/> on <paramref name="socket"/>.</summary>
    public abstract Task StartServerAsync(RosSocket socket, string name, TimeSpan step);

    /// <summary>An async-face client for <paramref name="name"/> on <paramref name="socket"/>, ready to send goals the server will hear.</summary>
    public abstract Task<FibonacciDialectClient> ConnectClientAsync(RosSocket socket, string name, TimeSpan limit);
}
