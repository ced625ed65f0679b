namespace RosSharp.RosBridgeClient.Actions.Core;

using System.Threading;
using System.Threading.Tasks;

/// <summary>Tasks of either dialect that nobody awaits: a cancel sent from a synchronous API.</summary>
internal static class Unawaited
{
    /// <summary>
    /// Lets <paramref name="task"/> run on unwatched: its failure (a closed socket) is the socket's
    /// news, already told, so it is observed here rather than raised as an unobserved exception.
    /// </summary>
    public static void Observe(Task task) =>
        _ = task.ContinueWith(static t => _ = t.Exception, CancellationToken.None, TaskContinuationOptions.OnlyOnFaulted | TaskContinuationOptions.ExecuteSynchronously, TaskScheduler.Default);
}
