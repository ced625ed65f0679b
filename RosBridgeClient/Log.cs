namespace RosSharp.RosBridgeClient;

/// <summary>
/// A line-of-text logger, as ROS# uses it (<c>new Log(x =&gt; Console.WriteLine(x))</c>).
/// For structured logging, give an <see cref="Microsoft.Extensions.Logging.ILogger"/> instead.
/// </summary>
/// <param name="message">The text to log.</param>
public delegate void Log(string message);
