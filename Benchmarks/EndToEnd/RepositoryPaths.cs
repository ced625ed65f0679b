namespace RosSharp.Benchmarks.EndToEnd;

using System;
using System.IO;

/// <summary>Where the repository is, found from the built program so it runs from any directory.</summary>
public static class RepositoryPaths
{
    public static string Root { get; } = FindRoot();

    public static string Benchmarks => Path.Combine(Root, "Benchmarks");

    private static string FindRoot()
    {
        foreach (string start in new[] { AppContext.BaseDirectory, Directory.GetCurrentDirectory() })
        {
            for (DirectoryInfo? dir = new(start); dir is not null; dir = dir.Parent)
            {
                if (File.Exists(Path.Combine(dir.FullName, "RosSharp.sln")))
                {
                    return dir.FullName;
                }
            }
        }

        throw new InvalidOperationException("RosSharp.sln not found above " + AppContext.BaseDirectory);
    }
}
