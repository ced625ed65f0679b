namespace RosSharp.Tests;

using System;
using System.Collections.Generic;
using System.Linq;
using Xunit.Abstractions;
using Xunit.Sdk;

/// <summary>Turns a <see cref="TestKindAttribute"/> into the trait <c>Kind</c> with the kind's name as its value.</summary>
public sealed class TestKindDiscoverer : ITraitDiscoverer
{
    /// <summary>The trait's name, as filters spell it: <c>--filter Kind=Unit</c>.</summary>
    public const string TraitName = "Kind";

    /// <inheritdoc />
    public IEnumerable<KeyValuePair<string, string>> GetTraits(IAttributeInfo traitAttribute)
    {
        // The runner may hand the enum argument over as the enum or as its underlying number.
        object argument = traitAttribute.GetConstructorArguments().Single();
        string kind = ((Kind)Enum.ToObject(typeof(Kind), argument)).ToString();
        yield return new KeyValuePair<string, string>(TraitName, kind);
    }
}
