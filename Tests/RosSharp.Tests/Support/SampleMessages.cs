namespace RosSharp.Tests.Support;

using System;
using System.Collections.Generic;
using System.Linq;
using System.Reflection;
using RosSharp.RosBridgeClient;

/// <summary>
/// Builds messages whose every field differs from its default, so a serializer that drops or
/// mangles a field cannot go unnoticed. Values are fixed, so their JSON can be written down.
/// </summary>
public static class SampleMessages
{
    /// <summary>The text every string field gets: accents, a symbol, CJK and a character outside the BMP.</summary>
    public const string Text = "héllo wörld ✓ 日本語 🤖";

    /// <summary>What every <c>uint8[]</c> field gets; its base64 form is <c>AAF/gP7/</c>.</summary>
    public static readonly byte[] Bytes = { 0, 1, 127, 128, 254, 255 };

    /// <summary>Every concrete message class in <paramref name="assembly"/>, so a new one cannot be forgotten.</summary>
    public static IEnumerable<Type> ConcreteMessageTypes(Assembly assembly) =>
        assembly.GetTypes()
            .Where(t => t.IsPublic && !t.IsAbstract && !t.IsGenericTypeDefinition && typeof(Message).IsAssignableFrom(t))
            .OrderBy(t => t.FullName, StringComparer.Ordinal);

    /// <summary>A <paramref name="type"/> with every public settable property set to a sample value.</summary>
    public static object Create(Type type)
    {
        object instance = Activator.CreateInstance(type)!;
        foreach (PropertyInfo property in type.GetProperties(BindingFlags.Public | BindingFlags.Instance))
        {
            if (property.SetMethod is { IsPublic: true })
            {
                property.SetValue(instance, SampleFor(property.PropertyType, property.GetValue(instance)));
            }
        }

        return instance;
    }

    private static object SampleFor(Type type, object? current) => type switch
    {
        _ when type == typeof(string) => Text,
        _ when type == typeof(bool) => !(bool)current!,
        _ when type == typeof(sbyte) => sbyte.MinValue,
        _ when type == typeof(byte) => byte.MaxValue,
        _ when type == typeof(short) => short.MinValue,
        _ when type == typeof(ushort) => ushort.MaxValue,
        _ when type == typeof(int) => int.MinValue,
        _ when type == typeof(uint) => uint.MaxValue,
        _ when type == typeof(long) => long.MinValue,
        _ when type == typeof(ulong) => ulong.MaxValue,
        _ when type == typeof(float) => 0.1f,
        _ when type == typeof(double) => 1e20,
        _ when type == typeof(byte[]) => Bytes.ToArray(),
        _ when type == typeof(int[]) => new[] { int.MinValue, -1, 0, int.MaxValue },
        _ when type == typeof(string[]) => new[] { Text, "", "/a/b" },
        _ when type == typeof(double[]) => new[] { 0.1, -1e20, 0 },
        _ when type == typeof(float[]) => new[] { 0.1f, -3e38f, 0f },
        _ when type == typeof(bool[]) => new[] { true, false },
        _ when type == typeof(sbyte[]) => new sbyte[] { sbyte.MinValue, 0, sbyte.MaxValue },
        _ when type == typeof(short[]) => new short[] { short.MinValue, 0, short.MaxValue },
        _ when type == typeof(ushort[]) => new ushort[] { 0, ushort.MaxValue },
        _ when type == typeof(uint[]) => new uint[] { 0, uint.MaxValue },
        _ when type == typeof(long[]) => new[] { long.MinValue, 0, long.MaxValue },
        _ when type == typeof(ulong[]) => new ulong[] { 0, ulong.MaxValue },
        _ when type.IsArray && typeof(Message).IsAssignableFrom(type.GetElementType()) => SampleArray(type.GetElementType()!),
        _ when typeof(Message).IsAssignableFrom(type) => Create(type),
        _ => throw new NotSupportedException($"SampleMessages has no sample for fields of type {type}; add one."),
    };

    /// <summary>Whether a message of <paramref name="type"/> holds any value of its own or its nested messages' (not only empty messages).</summary>
    public static bool HasValues(Type type) =>
        type.GetProperties(BindingFlags.Public | BindingFlags.Instance)
            .Any(property => !typeof(Message).IsAssignableFrom(property.PropertyType) || HasValues(property.PropertyType));

    private static Array SampleArray(Type element)
    {
        Array array = Array.CreateInstance(element, 2);
        array.SetValue(Create(element), 0);
        array.SetValue(Activator.CreateInstance(element), 1);
        return array;
    }
}
