namespace RosSharp.RosBridgeClient.Serializers;

using System;
using System.Collections.Concurrent;
using System.Collections.Generic;
using System.Reflection;

/// <summary>
/// Refuses a received message that holds <c>null</c> where its type has none: a string, an array
/// or a nested message that the JSON set to <c>null</c> (<c>{"data": null}</c> for
/// std_msgs/String). rosbridge refuses such a message with an error and delivers nothing; a
/// handler here must not get a null it cannot expect either. A float's <c>null</c> is not one of
/// these: it is read as NaN, as rosbridge writes NaN as <c>null</c>.
/// </summary>
/// <remarks>
/// Only members that a new instance of the type holds non-null are checked (generated messages
/// start every string, array and nested message filled), so a hand-written class that leaves a
/// field null by default keeps getting what it got.
/// </remarks>
internal static class NullFields
{
    private static readonly ConcurrentDictionary<Type, Member[]> Members = new();

    /// <summary>Throws when <paramref name="value"/>, a message, has a null where its type has none.</summary>
    /// <exception cref="RosSerializationException">A member is null.</exception>
    public static T Checked<T>(T value)
    {
        if (value is Message message)
        {
            Check(message, typeof(T).Name);
        }

        return value;
    }

    private static void Check(object message, string path)
    {
        foreach (Member member in Members.GetOrAdd(message.GetType(), Find))
        {
            object? value = member.Get(message);
            string where = path + "." + member.Name;
            if (value is null)
            {
                throw new RosSerializationException($"The JSON does not fit {where}: null where a {member.Kind} is due.");
            }

            if (value is Message nested)
            {
                Check(nested, where);
            }
            else if (value is Array array && !array.GetType().GetElementType()!.IsValueType)
            {
                for (int i = 0; i < array.Length; i++)
                {
                    object? element = array.GetValue(i);
                    if (element is null)
                    {
                        throw new RosSerializationException($"The JSON does not fit {where}[{i}]: null in an array of {array.GetType().GetElementType()!.Name}.");
                    }

                    if (element is Message nestedElement)
                    {
                        Check(nestedElement, $"{where}[{i}]");
                    }
                }
            }
        }
    }

    private static Member[] Find(Type type)
    {
        object? fresh;
        try
        {
            fresh = type.GetConstructor(Type.EmptyTypes) is null ? null : Activator.CreateInstance(type);
        }
        catch (TargetInvocationException)
        {
            fresh = null;
        }

        if (fresh is null)
        {
            return Array.Empty<Member>();
        }

        var members = new List<Member>();
        foreach (FieldInfo field in type.GetFields(BindingFlags.Public | BindingFlags.Instance))
        {
            if (!field.IsInitOnly && IsChecked(field.FieldType) && field.GetValue(fresh) is not null)
            {
                members.Add(new Member(field.Name, KindOf(field.FieldType), field.GetValue));
            }
        }

        foreach (PropertyInfo property in type.GetProperties(BindingFlags.Public | BindingFlags.Instance))
        {
            if (property.CanRead && property.CanWrite && property.GetIndexParameters().Length == 0 && IsChecked(property.PropertyType) && property.GetValue(fresh) is not null)
            {
                members.Add(new Member(property.Name, KindOf(property.PropertyType), property.GetValue));
            }
        }

        return members.ToArray();
    }

    private static bool IsChecked(Type type) => type == typeof(string) || type.IsArray || typeof(Message).IsAssignableFrom(type);

    private static string KindOf(Type type) => type == typeof(string) ? "string" : type.IsArray ? "array" : "message";

    private sealed class Member
    {
        public Member(string name, string kind, Func<object, object?> get)
        {
            Name = name;
            Kind = kind;
            Get = get;
        }

        public string Name { get; }

        public string Kind { get; }

        public Func<object, object?> Get { get; }
    }
}
