namespace RosSharp.MessageGeneration.Internal;

using System;
using System.Collections.Generic;
using System.Globalization;
using System.Text;

/// <summary>Reads constant and default values as genmsg (ROS 1) and rosidl (ROS 2) read them.</summary>
internal static class ValueParser
{
    /// <summary>
    /// One value of primitive <paramref name="type"/>, or <c>null</c> with <paramref name="error"/> set.
    /// <paramref name="verbatimString"/>: ROS 1's string constants are the rest of the line as written, quotes included.
    /// </summary>
    public static object? Parse(FieldType type, string text, bool verbatimString, out string? error)
    {
        error = null;
        string name = type.Name;
        if (Primitives.IsString(name))
        {
            string? value = verbatimString ? text : Unquote(text, out error);
            if (value is not null && type.StringBound is int bound && value.Length > bound)
            {
                error = $"the string is {value.Length} characters long, more than the bound {bound}";
                return null;
            }

            return value;
        }

        switch (Primitives.CSharpType(name))
        {
            case "bool":
                if (text == "1" || string.Equals(text, "true", StringComparison.OrdinalIgnoreCase))
                {
                    return true;
                }

                if (text == "0" || string.Equals(text, "false", StringComparison.OrdinalIgnoreCase))
                {
                    return false;
                }

                error = "a bool is true, false, 1 or 0";
                return null;
            case "float":
            case "double":
                if (!double.TryParse(text, NumberStyles.Float, CultureInfo.InvariantCulture, out double number) || double.IsNaN(number) || double.IsInfinity(number)
                    || (name == "float32" && Math.Abs(number) > float.MaxValue))
                {
                    error = $"not a finite {name}";
                    return null;
                }

                return number;
            case "ulong":
                if (!ulong.TryParse(text, NumberStyles.None, CultureInfo.InvariantCulture, out ulong big))
                {
                    error = $"not a uint64 (0 to {ulong.MaxValue})";
                    return null;
                }

                return big;
            default:
                (long min, long max) = IntegerRange(name);
                if (!long.TryParse(text, NumberStyles.AllowLeadingSign, CultureInfo.InvariantCulture, out long integer) || integer < min || integer > max)
                {
                    error = $"not a {name} ({min} to {max})";
                    return null;
                }

                return integer;
        }
    }

    /// <summary>The elements of a ROS 2 array default <c>[a, b]</c>: commas inside quotes do not split.</summary>
    public static List<string>? SplitArray(string text, out string? error)
    {
        error = null;
        if (text.Length < 2 || text[0] != '[' || text[text.Length - 1] != ']')
        {
            error = "an array default is written [a, b, ...]";
            return null;
        }

        var elements = new List<string>();
        string inner = text.Substring(1, text.Length - 2);
        if (inner.Trim().Length == 0)
        {
            return elements;
        }

        var current = new StringBuilder();
        char quote = '\0';
        for (int i = 0; i < inner.Length; i++)
        {
            char c = inner[i];
            if (quote != '\0')
            {
                current.Append(c);
                if (c == '\\' && i + 1 < inner.Length)
                {
                    current.Append(inner[++i]);
                }
                else if (c == quote)
                {
                    quote = '\0';
                }
            }
            else if (c == ',')
            {
                elements.Add(current.ToString().Trim());
                current.Clear();
            }
            else
            {
                if (c == '"' || c == '\'')
                {
                    quote = c;
                }

                current.Append(c);
            }
        }

        elements.Add(current.ToString().Trim());
        if (elements.Exists(element => element.Length == 0))
        {
            error = "an array default has an empty element";
            return null;
        }

        return elements;
    }

    /// <summary>The index of the <c>#</c> that starts a comment, skipping any inside quotes (ROS 2 string values); -1 if none.</summary>
    public static int CommentStart(string line, bool quotesHide)
    {
        char quote = '\0';
        for (int i = 0; i < line.Length; i++)
        {
            char c = line[i];
            if (quote != '\0')
            {
                if (c == '\\')
                {
                    i++;
                }
                else if (c == quote)
                {
                    quote = '\0';
                }
            }
            else if (c == '#')
            {
                return i;
            }
            else if (quotesHide && (c == '"' || c == '\''))
            {
                quote = c;
            }
        }

        return -1;
    }

    /// <summary>A ROS 2 string value: quoted with ' or " (backslash escapes the quote and itself), or bare.</summary>
    private static string? Unquote(string text, out string? error)
    {
        error = null;
        if (text.Length == 0 || (text[0] != '"' && text[0] != '\''))
        {
            return text;
        }

        char quote = text[0];
        var value = new StringBuilder();
        for (int i = 1; i < text.Length; i++)
        {
            char c = text[i];
            if (c == '\\' && i + 1 < text.Length)
            {
                char next = text[++i];
                value.Append(next switch { 'n' => '\n', 't' => '\t', 'r' => '\r', _ => next });
            }
            else if (c == quote)
            {
                if (i != text.Length - 1)
                {
                    error = $"text follows the closing {quote}";
                    return null;
                }

                return value.ToString();
            }
            else
            {
                value.Append(c);
            }
        }

        error = $"the string has no closing {quote}";
        return null;
    }

    private static (long Min, long Max) IntegerRange(string name) => Primitives.CSharpType(name) switch
    {
        "sbyte" => (sbyte.MinValue, sbyte.MaxValue),
        "byte" => (byte.MinValue, byte.MaxValue),
        "short" => (short.MinValue, short.MaxValue),
        "ushort" => (ushort.MinValue, ushort.MaxValue),
        "int" => (int.MinValue, int.MaxValue),
        "uint" => (uint.MinValue, uint.MaxValue),
        _ => (long.MinValue, long.MaxValue),
    };
}
