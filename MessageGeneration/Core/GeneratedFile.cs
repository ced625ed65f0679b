namespace RosSharp.MessageGeneration;

/// <summary>One C# source file the emitter wrote: one public type.</summary>
public sealed class GeneratedFile
{
    internal GeneratedFile(string fileName, string @namespace, string className, string text)
    {
        FileName = fileName;
        Namespace = @namespace;
        ClassName = className;
        Text = text;
    }

    /// <summary>The file's name, the class's name with <c>.cs</c> (<c>FibonacciGoal.cs</c>); unique within its namespace.</summary>
    public string FileName { get; }

    /// <summary>The namespace the class is in.</summary>
    public string Namespace { get; }

    /// <summary>The class's name.</summary>
    public string ClassName { get; }

    /// <summary>The C# source.</summary>
    public string Text { get; }
}
