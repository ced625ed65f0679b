namespace RosSharp.Tests.MessageGeneration;

using System;
using System.Linq;
using System.Reflection;
using System.Text;
using RosSharp.RosBridgeClient.Serializers;

/// <summary>What user code and the wire see of a message class, to compare a generated one with a hand-written one.</summary>
internal static class MessageShape
{
    /// <summary>Public properties (inherited too) and constants, with their types by full name and the constants' values.</summary>
    public static string[] Members(Type type) =>
        type.GetProperties(BindingFlags.Public | BindingFlags.Instance).Select(property => $"{property.Name}: {Describe(property.PropertyType)} {{ get{(property.CanWrite ? "; set" : "")}; }}")
            .Concat(type.GetFields(BindingFlags.Public | BindingFlags.Static | BindingFlags.FlattenHierarchy).Select(field => $"const {field.Name}: {Describe(field.FieldType)} = {field.GetRawConstantValue()}"))
            .OrderBy(member => member, StringComparer.Ordinal)
            .ToArray();

    /// <summary>A type by its full name, generic arguments spelled out the same way.</summary>
    public static string Describe(Type type) =>
        type.IsGenericType
            ? type.GetGenericTypeDefinition().FullName + "<" + string.Join(", ", type.GetGenericArguments().Select(Describe)) + ">"
            : type.FullName!;

    /// <summary>The message as the default serializer writes it.</summary>
    public static string Json(object message) => Encoding.UTF8.GetString(MicrosoftSerializer.Instance.Serialize(message));
}
