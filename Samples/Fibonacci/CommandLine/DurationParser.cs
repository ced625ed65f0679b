namespace RosSharp.Samples.Fibonacci.CommandLine;

using System;
using System.CommandLine.Parsing;
using System.Globalization;

/// <summary>Reads durations as people write them on a command line: <c>500ms</c>, <c>1.5s</c>, <c>2m</c>, or plain seconds.</summary>
public static class DurationParser
{
    /// <summary>Parses <paramref name="text"/>, or returns <c>null</c> when it is not a duration.</summary>
    public static TimeSpan? TryParse(string text)
    {
        if (string.IsNullOrWhiteSpace(text))
        {
            return null;
        }

        text = text.Trim();
        (string number, double scale) = text switch
        {
            _ when text.EndsWith("ms", StringComparison.OrdinalIgnoreCase) => (text[..^2], 1.0),
            _ when text.EndsWith('s') => (text[..^1], 1000.0),
            _ when text.EndsWith('m') => (text[..^1], 60_000.0),
            _ => (text, 1000.0),
        };
        return double.TryParse(number, NumberStyles.Float, CultureInfo.InvariantCulture, out double value) && value >= 0 && !double.IsInfinity(value)
            ? TimeSpan.FromMilliseconds(value * scale)
            : null;
    }

    /// <summary>A System.CommandLine parser for a duration option; an invalid value is a one-line error.</summary>
    public static TimeSpan? Parse(ArgumentResult result)
    {
        string token = result.Tokens.Count > 0 ? result.Tokens[0].Value : "";
        TimeSpan? value = TryParse(token);
        if (value is null)
        {
            result.AddError($"'{token}' is not a duration; write it like 500ms, 1.5s or 2m.");
        }

        return value;
    }
}
