namespace RosSharp.Tests.Support;

using System;
using System.Runtime.CompilerServices;
using System.Threading;

/// <summary>Process-wide settings for the test run, applied once when the test assembly loads.</summary>
internal static class TestEnvironment
{
    /// <summary>
    /// Several tests block thread-pool threads on purpose (handlers that wait, to prove that a
    /// blocked consumer holds up only itself), while others run a socket's loops on the same
    /// pool. On a two-core machine the pool starts with two threads and adds more only about
    /// once a second, so those tests would pass but stall for seconds. A larger floor keeps the
    /// suite fast without changing what it proves.
    /// </summary>
#pragma warning disable CA2255 // A test assembly is the place for process-wide test settings.
    [ModuleInitializer]
#pragma warning restore CA2255
    internal static void RaiseThreadPoolFloor()
    {
        ThreadPool.GetMinThreads(out int workers, out int completionPorts);
        ThreadPool.SetMinThreads(Math.Max(workers, 32), Math.Max(completionPorts, 32));
    }
}
