namespace RosSharp.MessageGeneration;

using System;

/// <summary>A definition that cannot be read, with the file and line where it goes wrong.</summary>
public sealed class MessageDefinitionException : Exception
{
    /// <summary>Creates the exception; its <see cref="Exception.Message"/> reads <c>file:line: problem</c>.</summary>
    /// <param name="file">The definition's file name, as given to the parser.</param>
    /// <param name="line">The 1-based line number.</param>
    /// <param name="problem">What is wrong, in a sentence.</param>
    public MessageDefinitionException(string file, int line, string problem)
        : base($"{file}:{line}: {problem}")
    {
        File = file;
        Line = line;
        Problem = problem;
    }

    /// <summary>The definition's file name, as given to the parser.</summary>
    public string File { get; }

    /// <summary>The 1-based line number of the offending line.</summary>
    public int Line { get; }

    /// <summary>What is wrong, without the file and line.</summary>
    public string Problem { get; }
}
