namespace RosSharp.Tests.Packaging;

using System;
using System.IO;

/// <summary>The repository the tests were built from, found from the test assembly's folder upwards.</summary>
internal static class SourceTree
{
    private static readonly Lazy<string> RootPath = new(FindRoot);

    /// <summary>The folder holding <c>RosSharp.sln</c>.</summary>
    public static string Root => RootPath.Value;

    /// <summary>A path inside the repository, from its parts relative to the root.</summary>
    public static string PathOf(params string[] parts) => Path.Combine(Root, Path.Combine(parts));

    // Walking up from the binaries rather than using [CallerFilePath]: CI builds map source paths
    // to /_/ for determinism, and the test must find the real files all the same.
    private static string FindRoot()
    {
        for (DirectoryInfo? folder = new(AppContext.BaseDirectory); folder is not null; folder = folder.Parent)
        {
            if (File.Exists(Path.Combine(folder.FullName, "RosSharp.sln")))
            {
                return folder.FullName;
            }
        }

        throw new InvalidOperationException($"No RosSharp.sln above {AppContext.BaseDirectory}: these tests run from the repository's build output.");
    }
}
