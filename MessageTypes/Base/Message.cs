namespace RosSharp.RosBridgeClient;

using System;
using System.Collections.Concurrent;
using System.Reflection;

/// <summary>
/// Base of every ROS message class. A message class declares its ROS type name in a
/// <c>public const string RosMessageName</c> (for example <c>"std_msgs/String"</c>); a constant
/// is never serialized, so the JSON carries only the message's fields.
/// </summary>
public abstract class Message
{
    private static readonly ConcurrentDictionary<Type, string> Names = new();

    /// <summary>The ROS type name that <typeparamref name="T"/> declares in its <c>RosMessageName</c> constant.</summary>
    /// <exception cref="ArgumentException">The type declares no <c>RosMessageName</c> constant.</exception>
    public static string GetRosMessageName<T>() => GetRosMessageName(typeof(T));

    /// <summary>The ROS type name that <paramref name="type"/> declares in its <c>RosMessageName</c> constant.</summary>
    /// <exception cref="ArgumentException">The type declares no <c>RosMessageName</c> constant.</exception>
    public static string GetRosMessageName(Type type)
    {
        if (type is null)
        {
            throw new ArgumentNullException(nameof(type));
        }

        return Names.GetOrAdd(type, static t =>
        {
            FieldInfo? field = t.GetField("RosMessageName", BindingFlags.Public | BindingFlags.Static | BindingFlags.FlattenHierarchy);
            if (field?.GetValue(null) is string name && name.Length > 0)
            {
                return name;
            }

            throw new ArgumentException($"{t.FullName} declares no 'public const string RosMessageName'.", nameof(type));
        });
    }
}
