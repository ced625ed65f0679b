namespace RosSharp.Bridge.Types;

using System;

/// <summary>A message that does not fit its type's definition; the text names the type and the field.</summary>
internal sealed class ConformanceException : Exception
{
    public ConformanceException(string message)
        : base(message)
    {
    }
}
