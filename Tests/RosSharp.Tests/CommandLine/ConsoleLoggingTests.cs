namespace RosSharp.Tests.CommandLine;

using System;
using System.Linq;
using Microsoft.Extensions.DependencyInjection;
using Microsoft.Extensions.Logging;
using Microsoft.Extensions.Logging.Console;
using Microsoft.Extensions.Options;
using RosSharp.Samples.Fibonacci.CommandLine;
using Xunit;

[TestKind(Kind.Unit)]
public class ConsoleLoggingTests
{
    [Fact]
    public void Without_verbose_no_level_is_logged()
    {
        using ILoggerFactory logging = ConsoleLogging.Create(verbose: false);
        ILogger logger = logging.CreateLogger(ConsoleLogging.SocketCategory);

        Assert.All(Enum.GetValues<LogLevel>(), level => Assert.False(logger.IsEnabled(level), $"{level} is enabled"));
    }

    [Fact]
    public void With_verbose_debug_and_up_is_logged_on_single_lines_and_all_of_it_to_standard_error()
    {
        using ServiceProvider services = new ServiceCollection().AddLogging(ConsoleLogging.Configure).BuildServiceProvider();
        ILogger logger = services.GetRequiredService<ILoggerFactory>().CreateLogger(ConsoleLogging.SocketCategory);

        Assert.False(logger.IsEnabled(LogLevel.Trace));
        Assert.True(logger.IsEnabled(LogLevel.Debug));
        Assert.True(logger.IsEnabled(LogLevel.Error));
        Assert.Single(services.GetServices<ILoggerProvider>().OfType<ConsoleLoggerProvider>());

        // Standard output carries the reference lines that scripts parse; logs must never land there.
        Assert.Equal(LogLevel.Trace, services.GetRequiredService<IOptionsMonitor<ConsoleLoggerOptions>>().CurrentValue.LogToStandardErrorThreshold);
        Assert.True(services.GetRequiredService<IOptionsMonitor<SimpleConsoleFormatterOptions>>().CurrentValue.SingleLine);
    }
}
