namespace RosSharp.MessageGeneration.Tool;

using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Text.RegularExpressions;
using System.Xml;
using System.Xml.Linq;

/// <summary>
/// Finds the definition files that the command line's paths name: a single file, a package folder
/// (its <c>msg/*.msg</c>, <c>srv/*.srv</c> and <c>action/*.action</c>), or a folder searched for
/// package folders at any depth, as RosMsgGen's <c>--recursive</c> does.
/// </summary>
internal sealed class InputCollector
{
    private static readonly string[] Kinds = { "msg", "srv", "action" };
    private static readonly Regex PackageName = new("^[A-Za-z][A-Za-z0-9_]*$", RegexOptions.CultureInvariant);

    private readonly string? packageOverride;
    private readonly List<DefinitionSource> sources = new();
    private readonly HashSet<string> seen = new(StringComparer.Ordinal);
    private readonly HashSet<string> packages = new(StringComparer.Ordinal);

    /// <param name="packageOverride">The package name for every file, in place of the folders' (RosMsgGen's <c>--ros-package-name</c>).</param>
    public InputCollector(string? packageOverride)
    {
        this.packageOverride = packageOverride;
    }

    /// <summary>The files found so far, each once, in the order found.</summary>
    public IReadOnlyList<DefinitionSource> Sources => sources;

    /// <summary>The packages the files belong to.</summary>
    public int PackageCount => packages.Count;

    /// <summary>Problems found so far, each <c>path: problem</c> or <c>path:line: problem</c>.</summary>
    public List<string> Errors { get; } = new();

    /// <summary>Adds the definitions <paramref name="path"/> names.</summary>
    public void Add(string path)
    {
        int before = sources.Count;
        if (File.Exists(path))
        {
            string extension = Path.GetExtension(path);
            if (!Kinds.Any(kind => extension == "." + kind))
            {
                Errors.Add($"{path}: not a .msg, .srv or .action file");
                return;
            }

            // pkg/msg/Name.msg belongs to pkg, as RosMsgGen reads it; a file elsewhere to its own folder.
            string folder = Path.GetDirectoryName(Path.GetFullPath(path))!;
            bool inKindFolder = Kinds.Contains(Path.GetFileName(folder));
            string packageFolder = inKindFolder ? Path.GetDirectoryName(folder)! : folder;
            // Errors name the package folder as the user's path spells it, or in full when it does not.
            string? given = Path.GetDirectoryName(path);
            given = inKindFolder ? Path.GetDirectoryName(given) : given;
            if (PackageOf(packageFolder, string.IsNullOrEmpty(given) ? packageFolder : given) is string package)
            {
                AddFile(path, package);
            }

            return;
        }

        if (!Directory.Exists(path))
        {
            Errors.Add($"{path}: no such file or folder");
            return;
        }

        int errors = Errors.Count;
        try
        {
            if (IsPackageFolder(path))
            {
                AddPackage(path);
            }
            else
            {
                AddPackagesUnder(path);
            }
        }
        catch (Exception e) when (e is IOException or UnauthorizedAccessException)
        {
            Errors.Add($"{path}: cannot be read: {e.Message}");
            return;
        }

        if (sources.Count == before && Errors.Count == errors)
        {
            Errors.Add($"{path}: no .msg, .srv or .action files in msg/, srv/ or action/ of any package folder here");
        }
    }

    private static bool IsPackageFolder(string folder) =>
        File.Exists(Path.Combine(folder, "package.xml")) || Kinds.Any(kind => Directory.Exists(Path.Combine(folder, kind)));

    private void AddPackagesUnder(string folder)
    {
        foreach (string child in Sorted(Directory.GetDirectories(folder)))
        {
            // .git and the like hold no packages.
            if (Path.GetFileName(child).StartsWith('.'))
            {
                continue;
            }

            if (IsPackageFolder(child))
            {
                AddPackage(child);
            }
            else
            {
                AddPackagesUnder(child);
            }
        }
    }

    private void AddPackage(string folder)
    {
        if (PackageOf(Path.GetFullPath(folder), folder) is not string package)
        {
            return;
        }

        foreach (string kind in Kinds)
        {
            string kindFolder = Path.Combine(folder, kind);
            if (Directory.Exists(kindFolder))
            {
                foreach (string file in Sorted(Directory.GetFiles(kindFolder, "*." + kind)))
                {
                    // GetFiles' pattern also matches longer extensions (*.msg finds a.msgx).
                    if (Path.GetExtension(file) == "." + kind)
                    {
                        AddFile(file, package);
                    }
                }
            }
        }
    }

    private void AddFile(string path, string package)
    {
        if (seen.Add(Path.GetFullPath(path)))
        {
            sources.Add(new DefinitionSource(Path.GetFullPath(path), path, package));
            packages.Add(package);
        }
    }

    /// <summary>The package's name: the override, else package.xml's <c>&lt;name&gt;</c>, else the folder's name.</summary>
    /// <param name="fullFolder">The package folder's absolute path.</param>
    /// <param name="displayFolder">The folder as the user would name it, for errors.</param>
    private string? PackageOf(string fullFolder, string displayFolder)
    {
        string name = packageOverride ?? Path.GetFileName(fullFolder.TrimEnd(Path.DirectorySeparatorChar, Path.AltDirectorySeparatorChar));
        string source = $"{displayFolder}: the folder's name";
        string manifest = Path.Combine(fullFolder, "package.xml");
        if (packageOverride is null && File.Exists(manifest))
        {
            string shown = Path.Combine(displayFolder, "package.xml");
            try
            {
                XElement? element = XDocument.Load(manifest, LoadOptions.SetLineInfo).Root?.Element("name");
                if (element is not null)
                {
                    name = element.Value.Trim();
                    source = $"{shown}:{((IXmlLineInfo)element).LineNumber}: <name>";
                }
            }
            catch (XmlException e)
            {
                Errors.Add($"{shown}:{e.LineNumber}: not well-formed XML: {e.Message}");
                return null;
            }
            catch (Exception e) when (e is IOException or UnauthorizedAccessException)
            {
                Errors.Add($"{shown}: cannot be read: {e.Message}");
                return null;
            }
        }

        if (!PackageName.IsMatch(name))
        {
            Errors.Add(packageOverride is null
                ? $"{source} '{name}' is not a ROS package name; give one with --package-name"
                : $"--package-name '{name}' is not a ROS package name");
            return null;
        }

        return name;
    }

    private static IEnumerable<string> Sorted(IEnumerable<string> paths) => paths.OrderBy(path => path, StringComparer.Ordinal);
}
