namespace RosSharp.RosBridgeClient.Actions.Core;

using System;
using System.Threading.Tasks;

/// <summary>
/// How both dialects' managed servers read the outcome of a goal's execute delegate: a returned
/// result, an <see cref="OperationCanceledException"/> after a cancel was asked for, or any other
/// failure. Each dialect decides what those mean for its own state machine.
/// </summary>
internal static class GoalExecution
{
    public static async Task RunAsync<TResult>(
        Func<Task<TResult>> execute,
        Func<bool> isCancelRequested,
        Action<TResult> returned,
        Action canceled,
        Action<Exception> failed)
    {
        try
        {
            returned(await execute().ConfigureAwait(false));
        }
        catch (OperationCanceledException) when (isCancelRequested())
        {
            canceled();
        }
#pragma warning disable CA1031 // Whatever the handler throws ends its goal; the server goes on.
        catch (Exception e)
#pragma warning restore CA1031
        {
            failed(e);
        }
    }
}
