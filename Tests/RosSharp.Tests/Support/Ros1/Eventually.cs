namespace RosSharp.Tests.Support.Ros1;

using System;
using System.Diagnostics;
using System.Threading.Tasks;
using Xunit.Sdk;

/// <summary>Polling with a deadline, instead of sleeping and hoping.</summary>
public static class Eventually
{
    public static readonly TimeSpan Timeout = TimeSpan.FromSeconds(10);

    public static async Task TrueAsync(Func<bool> condition, string what, TimeSpan? timeout = null)
    {
        var clock = Stopwatch.StartNew();
        while (!condition())
        {
            if (clock.Elapsed > (timeout ?? Timeout))
            {
                throw new XunitException($"Timed out after {clock.Elapsed.TotalSeconds:0.0} s waiting until {what}.");
            }

            await Task.Delay(10);
        }
    }

    /// <summary>Awaits <paramref name="task"/> for at most the default timeout, failing the test with <paramref name="what"/>.</summary>
    public static async Task<T> Within<T>(this Task<T> task, string what, TimeSpan? timeout = null)
    {
        if (await Task.WhenAny(task, Task.Delay(timeout ?? Timeout)) != task)
        {
            throw new XunitException($"Timed out waiting for {what}.");
        }

        return await task;
    }
}
