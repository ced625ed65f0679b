namespace RosSharp.RosBridgeProtocol.Compression;

/// <summary>What the elements of an RFC 8746 typed array are.</summary>
internal enum TypedArrayKind
{
    Unsigned,
    Signed,
    Float,
}
