namespace RosSharp.Tests;

/// <summary>
/// What a test class needs in order to run, which decides the lane it runs in
/// (<c>dotnet test --filter Kind=Unit</c>); every test class names exactly one with <see cref="TestKindAttribute"/>.
/// </summary>
public enum Kind
{
    /// <summary>In process only: no sockets, no processes, no Node, no files but the source tree read.</summary>
    Unit,

    /// <summary>Real WebSockets on 127.0.0.1, against a bridge (the embedded one or a scripted stand-in) in this process.</summary>
    Integration,

    /// <summary>Starts a console program, or dotnet itself, as a process.</summary>
    Programs,

    /// <summary>Talks to roslibjs running under Node.</summary>
    Interop,

    /// <summary>Packs packages and builds projects that consume them, or inspects the public API and the packages' contents.</summary>
    Packaging,

    /// <summary>Needs a real rosbridge rig; skipped unless its environment variables name one.</summary>
    RealRos,
}
