namespace RosSharp.Benchmarks.EndToEnd;

using System;
using System.Diagnostics;
using System.Globalization;
using System.IO;
using System.Text.Json;
using System.Threading.Tasks;

/// <summary>
/// A native ROS 1 publisher of images (rospy_image_publisher.py beside this file), run by a Python
/// with rospy in this process's ROS environment: it publishes probes until told how many images to
/// publish, and ends as a ROS node does (unregistering from the master) once disposed.
/// </summary>
public sealed class RospyImagePublisher : IAsyncDisposable
{
    private readonly Process script;

    private RospyImagePublisher(Process script)
    {
        this.script = script;
    }

    /// <summary>Starts publishing probes (encoding <see cref="CountingSubscriber.ProbeMark"/>) on <paramref name="topic"/>.</summary>
    public static RospyImagePublisher Start(string python, string topic, int bytes)
    {
        var start = new ProcessStartInfo(python) { RedirectStandardInput = true, RedirectStandardOutput = true, UseShellExecute = false };
        start.ArgumentList.Add(Path.Combine(RepositoryPaths.Benchmarks, "EndToEnd", "rospy_image_publisher.py"));
        start.ArgumentList.Add(topic);
        start.ArgumentList.Add(bytes.ToString(CultureInfo.InvariantCulture));
        return new RospyImagePublisher(Process.Start(start)!);
    }

    /// <summary>Publishes <paramref name="total"/> images in a plain loop; returns, once its calls have returned, how many it says it sent.</summary>
    public async Task<int> PublishAsync(int total)
    {
        await script.StandardInput.WriteLineAsync(total.ToString(CultureInfo.InvariantCulture));
        await script.StandardInput.FlushAsync();
        string line = await script.StandardOutput.ReadLineAsync().WaitAsync(Workload.Timeout)
            ?? throw new InvalidOperationException("rospy_image_publisher.py ended early (its errors are above)");
        using JsonDocument said = JsonDocument.Parse(line);
        return said.RootElement.GetProperty("sent").GetInt32();
    }

    public async ValueTask DisposeAsync()
    {
        // Closing its input lets it end as a ROS node does; killed only if it does not.
        script.StandardInput.Close();
        try
        {
            await script.WaitForExitAsync().WaitAsync(TimeSpan.FromSeconds(10));
        }
        catch (TimeoutException)
        {
            script.Kill(entireProcessTree: true);
        }

        script.Dispose();
    }
}
