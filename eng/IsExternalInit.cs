#if !NET5_0_OR_GREATER
namespace System.Runtime.CompilerServices
{
    // Lets netstandard2.1 builds use init-only properties and records.
    internal static class IsExternalInit
    {
    }
}
#endif
