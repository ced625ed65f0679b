namespace RosSharp.MessageGeneration.Internal;

using System.Collections.Generic;
using System.Globalization;
using System.Text;

/// <summary>ROS# naming rules: package to namespace, identifiers that are C# keywords, literals.</summary>
internal static class CSharpNames
{
    // ROS#'s list: the keywords, and the contextual ones, for which it writes '@' before a field name.
    private static readonly HashSet<string> Keywords = new()
    {
        "abstract", "as", "base", "bool", "break", "byte", "case", "catch", "char", "checked", "class", "const", "continue",
        "decimal", "default", "delegate", "do", "double", "else", "enum", "event", "explicit", "extern", "false", "finally",
        "fixed", "float", "for", "foreach", "goto", "if", "implicit", "in", "int", "interface", "internal", "is", "lock",
        "long", "namespace", "new", "null", "object", "operator", "out", "override", "params", "private", "protected",
        "public", "readonly", "ref", "return", "sbyte", "sealed", "short", "sizeof", "stackalloc", "static", "string",
        "struct", "switch", "this", "throw", "true", "try", "typeof", "uint", "ulong", "unchecked", "unsafe", "ushort",
        "using", "virtual", "void", "volatile", "while",
        "add", "allows", "alias", "and", "ascending", "args", "async", "await", "by", "descending", "dynamic", "equals", "extension",
        "field", "file", "from", "get", "global", "group", "init", "into", "join", "let", "managed",
        "nameof", "nint", "not", "notnull", "nuint", "on", "or", "orderby", "partial", "record", "remove", "required",
        "scoped", "select", "set", "unmanaged", "value", "var", "when", "where", "with", "yield",
    };

    /// <summary>
    /// ROS#'s namespace part for a package: a name with <c>_msgs</c>, <c>_srvs</c> or <c>_actions</c> loses
    /// its last underscore part and the rest is PascalCased (<c>geometry_msgs</c> → <c>Geometry</c>); other
    /// names are PascalCased whole (<c>action_tutorials_interfaces</c> → <c>ActionTutorialsInterfaces</c>).
    /// </summary>
    public static string PackageName(string package)
    {
        if (package.Contains("_msgs") || package.Contains("_srvs") || package.Contains("_actions"))
        {
            return PascalCase(package.Substring(0, package.LastIndexOf('_')));
        }

        return PascalCase(package);
    }

    /// <summary>The name as a C# identifier: '@' before a keyword, as ROS# does, so the JSON name stays the ROS name.</summary>
    public static string Identifier(string name) => Keywords.Contains(name) ? "@" + name : name;

    /// <summary>A C# string literal.</summary>
    public static string StringLiteral(string value)
    {
        var text = new StringBuilder(value.Length + 2).Append('"');
        foreach (char c in value)
        {
            switch (c)
            {
                case '"': text.Append("\\\""); break;
                case '\\': text.Append("\\\\"); break;
                case '\n': text.Append("\\n"); break;
                case '\r': text.Append("\\r"); break;
                case '\t': text.Append("\\t"); break;
                default:
                    if (char.IsControl(c) || c == '\u2028' || c == '\u2029' || c == '\u0085')
                    {
                        text.Append("\\u").Append(((int)c).ToString("x4", CultureInfo.InvariantCulture));
                    }
                    else
                    {
                        text.Append(c);
                    }

                    break;
            }
        }

        return text.Append('"').ToString();
    }

    /// <summary>Text for an XML doc comment.</summary>
    public static string Xml(string text) => text.Replace("&", "&amp;").Replace("<", "&lt;").Replace(">", "&gt;");

    private static string PascalCase(string name)
    {
        var text = new StringBuilder(name.Length);
        foreach (string word in name.Split('_'))
        {
            if (word.Length > 0)
            {
                text.Append(char.ToUpperInvariant(word[0])).Append(word, 1, word.Length - 1);
            }
        }

        return text.ToString();
    }
}
