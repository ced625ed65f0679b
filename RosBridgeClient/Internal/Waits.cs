namespace RosSharp.RosBridgeClient.Internal;

using System.Threading;
using System.Threading.Tasks;

/// <summary>Awaiting a task under a token, on every target (netstandard2.1 has no <c>Task.WaitAsync</c>), and not awaiting one safely.</summary>
internal static class Waits
{
    /// <summary>Awaits <paramref name="task"/>, or throws <see cref="System.OperationCanceledException"/> once <paramref name="cancellationToken"/> is canceled; the task itself runs on.</summary>
    public static async Task WaitAsync(Task task, CancellationToken cancellationToken)
    {
        if (!cancellationToken.CanBeCanceled)
        {
            await task.ConfigureAwait(false);
            return;
        }

        var canceled = new TaskCompletionSource<bool>(TaskCreationOptions.RunContinuationsAsynchronously);
        using (cancellationToken.Register(static s => ((TaskCompletionSource<bool>)s!).TrySetResult(true), canceled))
        {
            if (await Task.WhenAny(task, canceled.Task).ConfigureAwait(false) != task)
            {
                cancellationToken.ThrowIfCancellationRequested();
            }
        }

        await task.ConfigureAwait(false);
    }

    /// <summary>Marks a task nobody awaits as observed, so its failure is not an unobserved exception.</summary>
    public static void Observe(Task task) => _ = task.ContinueWith(
        t => _ = t.Exception,
        CancellationToken.None,
        TaskContinuationOptions.OnlyOnFaulted | TaskContinuationOptions.ExecuteSynchronously,
        TaskScheduler.Default);
}
