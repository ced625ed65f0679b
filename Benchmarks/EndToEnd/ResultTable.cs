namespace RosSharp.Benchmarks.EndToEnd;

using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;
using System.Linq;
using System.Runtime.InteropServices;
using System.Text;

/// <summary>One line of the table: a measurement, its ratios to the baselines of the same run, and its target.</summary>
public sealed record ResultRow(string Name, string Value, double? VsRelay = null, double? VsRoslibjs = null, string Target = "", bool? Met = null, double? VsRosSharp = null);

/// <summary>The markdown table the e2e command prints and writes, with the machine it ran on.</summary>
public sealed class ResultTable
{
    private readonly List<ResultRow> rows = new();

    public IReadOnlyList<ResultRow> Rows => rows;

    /// <summary>Whether every correctness check (lost or wrong goals) passed.</summary>
    public bool CorrectnessPassed { get; set; } = true;

    public void Add(ResultRow row) => rows.Add(row);

    public static string Machine()
    {
        string cpu = "unknown CPU";
        if (File.Exists("/proc/cpuinfo"))
        {
            cpu = File.ReadLines("/proc/cpuinfo").FirstOrDefault(l => l.StartsWith("model name", StringComparison.Ordinal))?.Split(':', 2)[1].Trim() ?? cpu;
        }

        return $"{Environment.ProcessorCount} cores (nproc), {cpu}, {RuntimeInformation.OSDescription}, .NET {Environment.Version}";
    }

    public string ToMarkdown(string command, TimeSpan took)
    {
        var text = new StringBuilder();
        text.AppendLine(CultureInfo.InvariantCulture, $"Date: {DateTime.UtcNow:yyyy-MM-dd HH:mm} UTC  ");
        text.AppendLine(CultureInfo.InvariantCulture, $"Machine: {Machine()}  ");
        text.AppendLine(CultureInfo.InvariantCulture, $"Command: `{command}` (took {took.TotalSeconds:0} s)  ");
        text.AppendLine(CultureInfo.InvariantCulture, $"Correctness: {(CorrectnessPassed ? "passed" : "FAILED")}");
        text.AppendLine();
        // The ROS# column only where ROS# was measured as a peer (e2e --rossharp-source).
        bool rosSharp = rows.Any(r => r.VsRosSharp is not null);
        text.AppendLine(rosSharp ? "| benchmark | result | vs relay limit | vs roslibjs | vs ROS# | target | met |" : "| benchmark | result | vs relay limit | vs roslibjs | target | met |");
        text.AppendLine(rosSharp ? "|---|---|---|---|---|---|---|" : "|---|---|---|---|---|---|");
        foreach (ResultRow row in rows)
        {
            string met = row.Met switch { true => "yes", false => "**no**", null => "" };
            string vsRosSharp = rosSharp ? $" {Ratio(row.VsRosSharp)} |" : "";
            text.AppendLine(CultureInfo.InvariantCulture, $"| {row.Name} | {row.Value} | {Ratio(row.VsRelay)} | {Ratio(row.VsRoslibjs)} |{vsRosSharp} {row.Target} | {met} |");
        }

        return text.ToString();
    }

    private static string Ratio(double? ratio) => ratio switch
    {
        null => "",
        < 10 => string.Create(CultureInfo.InvariantCulture, $"{ratio:0.00}×"),
        _ => string.Create(CultureInfo.InvariantCulture, $"{ratio:0}×"),
    };
}
