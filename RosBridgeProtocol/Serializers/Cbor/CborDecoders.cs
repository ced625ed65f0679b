namespace RosSharp.RosBridgeClient.Serializers.Cbor;

using System;
using System.Collections;
using System.Collections.Concurrent;
using System.Collections.Generic;
using System.Formats.Cbor;
using System.Linq;
using System.Reflection;

/// <summary>
/// The direct decoder of each type, made once per type and cached. It covers what message classes
/// are made of — the primitives, <c>string</c>, <c>byte[]</c>, arrays, and classes with a public
/// parameterless constructor whose public fields and properties are all settable and of such types,
/// with no serializer attributes. Any other type (<see cref="RawJson"/>, collections, enums,
/// nullable values, attributed or get-only members) has none and keeps the JSON route, so whatever
/// the serializers do with it stays as it was.
/// </summary>
internal static class CborDecoders
{
    /// <summary>System.Text.Json's default MaxDepth: deeper payloads take the JSON route, which decides.</summary>
    public const int MaxDepth = 64;

    private static readonly ConcurrentDictionary<Type, CborDecoder?> Cache = new();
    private static readonly object Gate = new();

    private static readonly Dictionary<Type, CborDecoder> Primitives = new()
    {
        [typeof(bool)] = new BooleanDecoder(),
        [typeof(sbyte)] = new IntegerDecoder<sbyte>(sbyte.MinValue, (ulong)sbyte.MaxValue, v => (sbyte)v, v => (sbyte)v),
        [typeof(byte)] = new IntegerDecoder<byte>(byte.MinValue, byte.MaxValue, v => (byte)v, v => (byte)v),
        [typeof(short)] = new IntegerDecoder<short>(short.MinValue, (ulong)short.MaxValue, v => (short)v, v => (short)v),
        [typeof(ushort)] = new IntegerDecoder<ushort>(ushort.MinValue, ushort.MaxValue, v => (ushort)v, v => (ushort)v),
        [typeof(int)] = new IntegerDecoder<int>(int.MinValue, int.MaxValue, v => (int)v, v => (int)v),
        [typeof(uint)] = new IntegerDecoder<uint>(uint.MinValue, uint.MaxValue, v => (uint)v, v => (uint)v),
        [typeof(long)] = new IntegerDecoder<long>(long.MinValue, long.MaxValue, v => v, v => (long)v),
        [typeof(ulong)] = new IntegerDecoder<ulong>(0, ulong.MaxValue, v => (ulong)v, v => v),
        [typeof(float)] = new FloatDecoder(),
        [typeof(double)] = new DoubleDecoder(),
        [typeof(string)] = new TextDecoder(),
        [typeof(byte[])] = new ByteArrayDecoder(),
    };

    /// <summary>Reads <paramref name="item"/> into a <typeparamref name="T"/>; <c>false</c> when the JSON route must decide instead.</summary>
    public static bool TryRead<T>(ReadOnlyMemory<byte> item, bool ignoreCase, out T value)
    {
        if (For(typeof(T)) is not CborDecoder<T> decoder)
        {
            value = default!;
            return false;
        }

        try
        {
            var reader = new CborReader(item, CborConformanceMode.Lax);
            value = decoder.Read(reader, ignoreCase, 0);
            return true;
        }
        catch (Exception e) when (e is CborMismatchException or CborContentException or InvalidOperationException or FormatException or System.Text.DecoderFallbackException)
        {
            value = default!;
            return false;
        }
    }

    /// <summary>The decoder of <paramref name="type"/>, or <c>null</c> when it has none.</summary>
    public static CborDecoder? For(Type type)
    {
        if (Cache.TryGetValue(type, out CborDecoder? known))
        {
            return known;
        }

        lock (Gate)
        {
            // Types being built, so a type that nests itself finds its own (unfinished) decoder.
            var building = new Dictionary<Type, CborDecoder?>();
            CborDecoder? decoder = Build(type, building);
            if (decoder is null)
            {
                // What was built on the way may hang on the failed type; it is built again if asked for.
                Cache[type] = null;
            }
            else
            {
                foreach (KeyValuePair<Type, CborDecoder?> built in building)
                {
                    Cache[built.Key] = built.Value;
                }
            }

            return decoder;
        }
    }

    private static CborDecoder? Build(Type type, Dictionary<Type, CborDecoder?> building)
    {
        if (Primitives.TryGetValue(type, out CborDecoder? primitive))
        {
            return primitive;
        }

        if (Cache.TryGetValue(type, out CborDecoder? cached) || building.TryGetValue(type, out cached))
        {
            return cached;
        }

        if (type.IsArray)
        {
            if (type.GetArrayRank() != 1 || Build(type.GetElementType()!, building) is not { } element)
            {
                return null;
            }

            return building[type] = (CborDecoder)Activator.CreateInstance(typeof(ArrayDecoder<>).MakeGenericType(type.GetElementType()!), element)!;
        }

        if (!IsPlainClass(type))
        {
            return null;
        }

        var decoder = (CborDecoder)Activator.CreateInstance(typeof(ObjectDecoder<>).MakeGenericType(type))!;
        building[type] = decoder;
        MemberDecoder[]? members = Members(type, building);
        if (members is null)
        {
            building[type] = null;
            return null;
        }

        typeof(ObjectDecoder<>).MakeGenericType(type).GetMethod(nameof(ObjectDecoder<object>.Complete))!.Invoke(decoder, new object[] { members });
        return decoder;
    }

    private static bool IsPlainClass(Type type) =>
        type.IsClass
        && !type.IsAbstract
        && !type.ContainsGenericParameters
        && type != typeof(RawJson)
        && type != typeof(object)
        && !(type.Namespace ?? "").StartsWith("System", StringComparison.Ordinal)
        && !(type.Namespace ?? "").StartsWith("Newtonsoft", StringComparison.Ordinal)
        && !typeof(IEnumerable).IsAssignableFrom(type)
        && type.GetConstructor(Type.EmptyTypes) is { IsPublic: true }
        && !HasSerializerAttribute(type);

    private static MemberDecoder[]? Members(Type type, Dictionary<Type, CborDecoder?> building)
    {
        var members = new List<MemberDecoder>();
        foreach (PropertyInfo property in type.GetProperties(BindingFlags.Public | BindingFlags.Instance))
        {
            if (property.GetIndexParameters().Length > 0)
            {
                continue;
            }

            // A get-only property: System.Text.Json leaves it, Newtonsoft may fill the object it holds.
            if (property.GetMethod is not { IsPublic: true } || property.SetMethod is not { IsPublic: true } || HasSerializerAttribute(property)
                || Build(property.PropertyType, building) is not { } value)
            {
                return null;
            }

            members.Add(Member(property.DeclaringType!, property.PropertyType, property.Name, property.SetMethod, value));
        }

        foreach (FieldInfo field in type.GetFields(BindingFlags.Public | BindingFlags.Instance))
        {
            if (field.IsInitOnly || HasSerializerAttribute(field) || Build(field.FieldType, building) is not { } value)
            {
                return null;
            }

            members.Add(FieldMember(field, value));
        }

        // Names the serializers would resolve by rules of their own (a hidden member, or two that differ by case).
        bool distinct = members.Select(m => m.Name).Distinct(StringComparer.OrdinalIgnoreCase).Count() == members.Count;
        return distinct ? members.ToArray() : null;
    }

    private static MemberDecoder Member(Type target, Type valueType, string name, MethodInfo setter, CborDecoder value)
    {
        Type setterType = typeof(Action<,>).MakeGenericType(target, valueType);
        Delegate set = setter.CreateDelegate(setterType);
        return (MemberDecoder)Activator.CreateInstance(typeof(MemberDecoder<,>).MakeGenericType(target, valueType), name, set, value)!;
    }

    private static MemberDecoder FieldMember(FieldInfo field, CborDecoder value)
    {
        MethodInfo make = typeof(CborDecoders).GetMethod(nameof(FieldSetter), BindingFlags.NonPublic | BindingFlags.Static)!.MakeGenericMethod(field.DeclaringType!, field.FieldType);
        Delegate set = (Delegate)make.Invoke(null, new object[] { field })!;
        return (MemberDecoder)Activator.CreateInstance(typeof(MemberDecoder<,>).MakeGenericType(field.DeclaringType!, field.FieldType), field.Name, set, value)!;
    }

    private static Action<TTarget, TValue> FieldSetter<TTarget, TValue>(FieldInfo field) => (target, value) => field.SetValue(target, value);

    // System.Text.Json's, Newtonsoft's and DataContract attributes all change how a member is read.
    private static bool HasSerializerAttribute(MemberInfo member) =>
        member.CustomAttributes.Any(a => a.AttributeType.Namespace is { } ns
            && (ns.StartsWith("System.Text.Json", StringComparison.Ordinal) || ns.StartsWith("Newtonsoft.Json", StringComparison.Ordinal) || ns == "System.Runtime.Serialization"));
}
