namespace RosSharp.Tests.Benchmarks;

using System;
using System.IO;
using System.Linq;
using System.Threading.Tasks;
using RosSharp.Tests.Programs;
using Xunit;

// The benchmark program, run as a process with e2e --quick, so it cannot rot unnoticed. Timings
// are the benchmark's business, never a test's: only that it ran, wrote its table and lost no goal.
// It runs alone, after the parallel tests: it loads both cores, which would slow them and itself.
[Collection(Name)]
[TestKind(Kind.Programs)]
public class QuickBenchmarkTests
{
    public const string Name = "Benchmarks, alone";

    [Fact]
    public async Task The_quick_end_to_end_benchmark_writes_its_table_and_loses_no_goal()
    {
        string output = Path.Combine(Path.GetTempPath(), $"rossharp-bench-{Guid.NewGuid():N}.md");
        try
        {
            await using ProgramProcess run = ProgramProcess.Start("Benchmarks", "RosSharp.Benchmarks", "e2e", "--quick", "--output", output);
            int exitCode = await run.ExitCodeAsync(TimeSpan.FromSeconds(180));

            Assert.True(exitCode == 0, "e2e --quick failed:\n" + run.AllText);
            string table = await File.ReadAllTextAsync(output);
            Assert.Contains("Correctness: passed", table);
            Assert.Contains("| relay limit, 64 B text frames |", table);
            string[] goalRows = table.Split('\n').Where(l => l.Contains("goals", StringComparison.Ordinal) || l.Contains("round trip", StringComparison.Ordinal)).ToArray();
            Assert.Equal(4, goalRows.Length);
            Assert.All(goalRows, row => Assert.Matches(@"lost 0, wrong 0 of \d+", row));
        }
        finally
        {
            File.Delete(output);
        }
    }
}
