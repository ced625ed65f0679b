namespace RosSharp.Tests.Packaging;

using System;
using System.IO;

/// <summary>A folder of its own under the system's temporary folder, deleted with everything in it on dispose.</summary>
internal sealed class TemporaryFolder : IDisposable
{
    private TemporaryFolder(string path)
    {
        Path = path;
    }

    /// <summary>The folder's full path.</summary>
    public string Path { get; }

    /// <summary>A new, empty folder whose name starts with <paramref name="stem"/> and is never reused.</summary>
    public static TemporaryFolder Create(string stem)
    {
        string path = System.IO.Path.Combine(System.IO.Path.GetTempPath(), $"{stem}-{Guid.NewGuid():N}");
        Directory.CreateDirectory(path);
        return new TemporaryFolder(path);
    }

    /// <summary>A path inside the folder.</summary>
    public string PathOf(params string[] parts) => System.IO.Path.Combine(Path, System.IO.Path.Combine(parts));

    public void Dispose()
    {
        try
        {
            Directory.Delete(Path, recursive: true);
        }
        catch (IOException)
        {
            // A file still held open; the folder's name is unique, so a leftover never disturbs a later run.
        }
        catch (UnauthorizedAccessException)
        {
        }
    }
}
