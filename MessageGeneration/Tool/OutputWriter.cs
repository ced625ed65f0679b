namespace RosSharp.MessageGeneration.Tool;

using System;
using System.Collections.Generic;
using System.IO;
using System.Text;

/// <summary>
/// Writes the planned files: each first to a temporary name beside its target, and only when all
/// of them are written is each renamed into place. A failure before that removes what it wrote
/// (temporary files and the folders it made), so the output folder is as it was.
/// </summary>
internal static class OutputWriter
{
    private static readonly UTF8Encoding Utf8 = new(encoderShouldEmitUTF8Identifier: false);

    /// <summary>Writes <paramref name="files"/> under <paramref name="output"/>, replacing files of the same name.</summary>
    /// <exception cref="IOException">A file or folder could not be written; nothing was.</exception>
    /// <exception cref="UnauthorizedAccessException">As <see cref="IOException"/>.</exception>
    public static void Write(string output, IReadOnlyList<PlannedFile> files)
    {
        var created = new List<string>();
        var staged = new List<(string Temporary, string Target)>();
        try
        {
            foreach (PlannedFile file in files)
            {
                string target = Path.Combine(output, file.RelativePath);
                CreateFolder(Path.GetDirectoryName(target)!, created);
                // Beside the target, so that the rename stays on one volume and is atomic.
                string temporary = Path.Combine(Path.GetDirectoryName(target)!, $".{Path.GetFileName(target)}.{Guid.NewGuid():N}.tmp");
                staged.Add((temporary, target));
                File.WriteAllText(temporary, file.Text, Utf8);
            }
        }
        catch (Exception e) when (e is IOException or UnauthorizedAccessException)
        {
            foreach ((string temporary, _) in staged)
            {
                TryDelete(temporary);
            }

            // Deepest first: a folder made inside another made one.
            for (int i = created.Count - 1; i >= 0; i--)
            {
                TryRemoveEmptyFolder(created[i]);
            }

            throw;
        }

        foreach ((string temporary, string target) in staged)
        {
            File.Move(temporary, target, overwrite: true);
        }
    }

    /// <summary>Creates <paramref name="folder"/> and any missing parents, noting each one made, outermost first.</summary>
    private static void CreateFolder(string folder, List<string> created)
    {
        var missing = new Stack<string>();
        for (string? current = Path.GetFullPath(folder); current is not null && !Directory.Exists(current); current = Path.GetDirectoryName(current))
        {
            missing.Push(current);
        }

        while (missing.Count > 0)
        {
            string next = missing.Pop();
            Directory.CreateDirectory(next);
            created.Add(next);
        }
    }

    private static void TryDelete(string file)
    {
        try
        {
            File.Delete(file);
        }
        catch (Exception e) when (e is IOException or UnauthorizedAccessException)
        {
            // Best effort: the original error is the one to report.
        }
    }

    private static void TryRemoveEmptyFolder(string folder)
    {
        try
        {
            if (Directory.Exists(folder) && Directory.GetFileSystemEntries(folder).Length == 0)
            {
                Directory.Delete(folder);
            }
        }
        catch (Exception e) when (e is IOException or UnauthorizedAccessException)
        {
            // Best effort, as in TryDelete.
        }
    }
}
