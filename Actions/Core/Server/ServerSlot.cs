namespace RosSharp.RosBridgeClient.Actions.Core;

using System.Threading;

/// <summary>
/// The one server that a reference face of either dialect (ROS#'s <c>Initialize</c> and
/// <c>Terminate</c>) holds: installed once, however many <c>Initialize</c> calls race, and stopped
/// by <c>Terminate</c>. Either dialect's server will do: both are an <see cref="IActionServer"/>.
/// </summary>
internal static class ServerSlot
{
    /// <summary>Puts <paramref name="created"/> in an empty <paramref name="slot"/> and starts it; a spare that lost the race is stopped, never started.</summary>
    public static void Install<TServer>(ref TServer? slot, TServer created)
        where TServer : class, IActionServer
    {
        if (Interlocked.CompareExchange(ref slot, created, null) is null)
        {
            created.Start();
        }
        else
        {
            created.StopAsync().GetAwaiter().GetResult();
        }
    }

    /// <summary>Empties <paramref name="slot"/> and stops the server it held, waiting for the stop (ROS#'s <c>Terminate</c> returns once it is done).</summary>
    public static void Terminate<TServer>(ref TServer? slot)
        where TServer : class, IActionServer =>
        Interlocked.Exchange(ref slot, null)?.StopAsync().GetAwaiter().GetResult();
}
