namespace RosSharp.Tests.Support;

using System;
using System.Threading.Tasks;

/// <summary>Waits for a condition by checking it often, with a deadline: tests never sleep for a guessed time.</summary>
public static class Poll
{
    /// <summary>How long a test waits for anything unless it says otherwise.</summary>
    public static readonly TimeSpan DefaultTimeout = TimeSpan.FromSeconds(10);

    /// <summary>Completes when <paramref name="condition"/> holds; fails, naming <paramref name="what"/>, once <paramref name="timeout"/> has passed.</summary>
    public static async Task UntilAsync(Func<bool> condition, string what, TimeSpan? timeout = null)
    {
        DateTime deadline = DateTime.UtcNow + (timeout ?? DefaultTimeout);
        while (!condition())
        {
            if (DateTime.UtcNow > deadline)
            {
                throw new TimeoutException($"Gave up waiting for {what} after {(timeout ?? DefaultTimeout).TotalSeconds:0.#} s.");
            }

            await Task.Delay(5).ConfigureAwait(false);
        }
    }
}
