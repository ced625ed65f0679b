namespace RosSharp.MessageGeneration;

using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;
using System.Text.RegularExpressions;
using RosSharp.MessageGeneration.Internal;

/// <summary>
/// Reads ROS interface definitions — <c>.msg</c>, <c>.srv</c> and <c>.action</c> — of either
/// dialect into an <see cref="InterfaceDefinition"/>, as genmsg (ROS 1) and rosidl (ROS 2) read them.
/// </summary>
public static class InterfaceParser
{
    private static readonly Regex Identifier = new("^[A-Za-z][A-Za-z0-9_]*$", RegexOptions.CultureInvariant);
    private static readonly Regex ConstantRest = new(@"^(?<name>[A-Za-z][A-Za-z0-9_]*)\s*=\s*(?<value>.*)$", RegexOptions.CultureInvariant | RegexOptions.Singleline);
    private static readonly Regex FieldRest = new(@"^(?<name>[A-Za-z][A-Za-z0-9_]*)(?:\s+(?<value>.+))?$", RegexOptions.CultureInvariant | RegexOptions.Singleline);
    private static readonly Regex Ros1StringConstant = new(@"^\s*string\s+(?<name>[A-Za-z][A-Za-z0-9_]*)\s*=(?<value>.*)$", RegexOptions.CultureInvariant);
    private static readonly Regex TypeToken = new(
        @"^(?<base>[A-Za-z][A-Za-z0-9_]*(?:/[A-Za-z][A-Za-z0-9_]*)?)(?:<=(?<bound>[^\[\]]*))?(?:\[(?<array>[^\[\]]*)\])?$",
        RegexOptions.CultureInvariant);

    /// <summary>Parses one definition file.</summary>
    /// <param name="packageName">The ROS package the file belongs to (<c>geometry_msgs</c>); bare type names resolve into it.</param>
    /// <param name="fileName">The file's name or path; its extension says message, service or action, its name the type's.</param>
    /// <param name="text">The file's content.</param>
    /// <param name="dialect">The ROS the file is written for.</param>
    /// <returns>The definition, each message with its constants and fields.</returns>
    /// <exception cref="MessageDefinitionException">The text is not a valid definition; names the file and line.</exception>
    /// <exception cref="ArgumentException">The package name is not a ROS package name.</exception>
    public static InterfaceDefinition Parse(string packageName, string fileName, string text, RosDialect dialect)
    {
        if (packageName is null || !Identifier.IsMatch(packageName))
        {
            throw new ArgumentException($"'{packageName}' is not a ROS package name.", nameof(packageName));
        }

        if (fileName is null)
        {
            throw new ArgumentNullException(nameof(fileName));
        }

        if (text is null)
        {
            throw new ArgumentNullException(nameof(text));
        }

        // A Windows path read on another system still names the file.
        string path = fileName.Replace('\\', '/');
        string extension = Path.GetExtension(path);
        InterfaceKind kind = extension switch
        {
            ".msg" => InterfaceKind.Message,
            ".srv" => InterfaceKind.Service,
            ".action" => InterfaceKind.Action,
            _ => throw new MessageDefinitionException(fileName, 1, $"the extension '{extension}' is none of .msg, .srv and .action"),
        };
        string name = Path.GetFileNameWithoutExtension(path);
        if (!Identifier.IsMatch(name))
        {
            throw new MessageDefinitionException(fileName, 1, $"'{name}' is not a ROS type name");
        }

        string[] lines = text.Replace("\r\n", "\n").Split('\n');
        List<(int First, int End)> sections = Sections(lines, kind, dialect, fileName);
        string[] suffixes = kind switch
        {
            InterfaceKind.Service => new[] { "Request", "Response" },
            InterfaceKind.Action => new[] { "Goal", "Result", "Feedback" },
            _ => new[] { "" },
        };

        string folder = kind switch { InterfaceKind.Service => "srv", InterfaceKind.Action => "action", _ => "msg" };
        string rosTypeName = dialect == RosDialect.Ros1 ? $"{packageName}/{name}" : $"{packageName}/{folder}/{name}";
        var messages = new List<MessageDefinition>();
        for (int i = 0; i < sections.Count; i++)
        {
            string messageName = name + suffixes[i];
            string rosMessageName = kind switch
            {
                // A service's request and response both carry the service's name, as ROS# writes them.
                InterfaceKind.Service => rosTypeName,
                _ when dialect == RosDialect.Ros1 => $"{packageName}/{messageName}",
                _ => $"{packageName}/{folder}/{messageName}",
            };
            var reader = new SectionReader(packageName, fileName, dialect);
            messages.Add(reader.Read(lines, sections[i].First, sections[i].End, messageName, rosMessageName));
        }

        return new InterfaceDefinition(packageName, name, kind, dialect, fileName, rosTypeName, messages);
    }

    /// <summary>The line ranges between <c>---</c> separators, checked against what the kind needs.</summary>
    private static List<(int First, int End)> Sections(string[] lines, InterfaceKind kind, RosDialect dialect, string fileName)
    {
        // genmsg drops a comment before looking for the separator; rosidl takes only the bare line.
        static string Bare(string line, RosDialect dialect) =>
            (dialect == RosDialect.Ros1 && line.IndexOf('#') is int hash and >= 0 ? line.Substring(0, hash) : line).Trim();

        int wanted = kind switch { InterfaceKind.Service => 2, InterfaceKind.Action => 3, _ => 1 };
        var sections = new List<(int, int)>();
        int first = 0;
        for (int i = 0; i < lines.Length; i++)
        {
            if (Bare(lines[i], dialect) != "---")
            {
                continue;
            }

            if (sections.Count + 1 == wanted)
            {
                string what = kind switch
                {
                    InterfaceKind.Message => "a .msg has no '---' separator",
                    InterfaceKind.Service => "a .srv has one '---' (request, response); this is a second",
                    _ => "an .action has two '---' (goal, result, feedback); this is a third",
                };
                throw new MessageDefinitionException(fileName, i + 1, what);
            }

            sections.Add((first, i));
            first = i + 1;
        }

        sections.Add((first, lines.Length));
        if (sections.Count < wanted)
        {
            string what = kind == InterfaceKind.Service
                ? "a .srv needs a '---' line between the request and the response"
                : $"an .action needs two '---' lines (goal, result, feedback); found {sections.Count - 1}";
            throw new MessageDefinitionException(fileName, lines.Length, what);
        }

        return sections;
    }

    /// <summary>Reads the lines of one message.</summary>
    private sealed class SectionReader
    {
        private readonly string package;
        private readonly string file;
        private readonly RosDialect dialect;
        private readonly List<ConstantDefinition> constants = new();
        private readonly List<FieldDefinition> fields = new();
        private readonly HashSet<string> names = new(StringComparer.Ordinal);
        private readonly List<string> pending = new();
        private string? header;

        public SectionReader(string package, string file, RosDialect dialect)
        {
            this.package = package;
            this.file = file;
            this.dialect = dialect;
        }

        public MessageDefinition Read(string[] lines, int first, int end, string name, string rosMessageName)
        {
            for (int i = first; i < end; i++)
            {
                ReadLine(lines[i], i + 1);
            }

            if (constants.Count == 0 && fields.Count == 0 && pending.Count > 0)
            {
                TakeHeader();
            }

            return new MessageDefinition(package, name, rosMessageName, header, constants, fields);
        }

        private void ReadLine(string line, int number)
        {
            if (dialect == RosDialect.Ros1 && Ros1StringConstant.Match(line) is { Success: true } constant)
            {
                // genmsg: a string constant is the whole rest of the line, '#' and quotes included.
                AddConstant(ReadType("string", number), constant.Groups["name"].Value, constant.Groups["value"].Value.Trim(), TakePending(), number);
                return;
            }

            int hash = ValueParser.CommentStart(line, quotesHide: dialect == RosDialect.Ros2);
            string? comment = hash < 0 ? null : CommentText(line.Substring(hash + 1));
            string content = (hash < 0 ? line : line.Substring(0, hash)).Trim();
            if (content.Length == 0)
            {
                if (comment is not null)
                {
                    pending.Add(comment);
                }
                else if (constants.Count == 0 && fields.Count == 0)
                {
                    TakeHeader();
                }
                else
                {
                    // A comment block set apart by a blank line documents nothing in particular.
                    pending.Clear();
                }

                return;
            }

            int space = IndexOfWhitespace(content);
            if (space < 0)
            {
                throw Error(number, $"'{content}' has a type but no name");
            }

            string typeText = content.Substring(0, space);
            string rest = content.Substring(space).Trim();
            if (comment is not null)
            {
                pending.Add(comment);
            }

            string? doc = TakePending();
            if (ConstantRest.Match(rest) is { Success: true } constantMatch)
            {
                AddConstant(ReadType(typeText, number), constantMatch.Groups["name"].Value, constantMatch.Groups["value"].Value.Trim(), doc, number);
                return;
            }

            Match field = FieldRest.Match(rest);
            if (!field.Success)
            {
                throw Error(number, $"'{rest}' is not a field name");
            }

            AddField(ReadType(typeText, number), field.Groups["name"].Value, field.Groups["value"].Success ? field.Groups["value"].Value.Trim() : null, doc, number);
        }

        private void AddConstant(FieldType type, string name, string valueText, string? doc, int number)
        {
            if (!type.IsPrimitive || type.Array != ArrayKind.None || Primitives.IsTime(type.Name))
            {
                throw Error(number, $"constant {name} is of type {type}; constants are of a primitive type other than time and duration, never arrays");
            }

            Claim(name, number);
            if (valueText.Length == 0 && !Primitives.IsString(type.Name))
            {
                throw Error(number, $"constant {name} has no value");
            }

            object value = ValueParser.Parse(type, valueText, verbatimString: dialect == RosDialect.Ros1, out string? error)
                ?? throw Error(number, $"bad value '{valueText}' for constant {name} of type {type}: {error}");
            constants.Add(new ConstantDefinition(name, type, value, doc, number));
        }

        private void AddField(FieldType type, string name, string? defaultText, string? doc, int number)
        {
            Claim(name, number);
            object? value = null;
            if (defaultText is not null)
            {
                if (dialect == RosDialect.Ros1)
                {
                    throw Error(number, $"unexpected '{defaultText}' after field {name}: ROS 1 has no default values");
                }

                if (!type.IsPrimitive)
                {
                    throw Error(number, $"field {name} of message type {type} cannot have a default value");
                }

                value = type.Array == ArrayKind.None ? ParseDefault(type, name, defaultText, number) : ParseArrayDefault(type, name, defaultText, number);
            }

            fields.Add(new FieldDefinition(name, type, value, doc, number));
        }

        private object ParseDefault(FieldType type, string name, string text, int number) =>
            ValueParser.Parse(type, text, verbatimString: false, out string? error)
            ?? throw Error(number, $"bad default value '{text}' for field {name} of type {type}: {error}");

        private IReadOnlyList<object> ParseArrayDefault(FieldType type, string name, string text, int number)
        {
            List<string> elements = ValueParser.SplitArray(text, out string? error)
                ?? throw Error(number, $"bad default value '{text}' for field {name} of type {type}: {error}");
            int length = type.ArrayLength ?? 0;
            if ((type.Array == ArrayKind.Fixed && elements.Count != length) || (type.Array == ArrayKind.Bounded && elements.Count > length))
            {
                throw Error(number, $"bad default value for field {name} of type {type}: {elements.Count} elements");
            }

            FieldType element = type.Element;
            return elements.ConvertAll(item => ParseDefault(element, name, item, number));
        }

        private void Claim(string name, int number)
        {
            if (!names.Add(name))
            {
                throw Error(number, $"'{name}' is defined twice");
            }
        }

        private FieldType ReadType(string text, int number)
        {
            Match match = TypeToken.Match(text);
            if (!match.Success)
            {
                throw Error(number, text.IndexOf('[') >= 0 ? $"malformed array bound in '{text}'" : $"malformed type '{text}'");
            }

            string baseName = match.Groups["base"].Value;
            string? package = null;
            int slash = baseName.IndexOf('/');
            if (slash >= 0)
            {
                package = baseName.Substring(0, slash);
                baseName = baseName.Substring(slash + 1);
            }
            else if (Primitives.IsPrimitiveOfOtherDialect(baseName, dialect))
            {
                throw Error(number, dialect == RosDialect.Ros2
                    ? $"'{baseName}' is a ROS 1 primitive; ROS 2 writes builtin_interfaces/{(baseName == "time" ? "Time" : "Duration")}"
                    : $"'{baseName}' is a ROS 2 primitive, not one of ROS 1");
            }
            else if (!Primitives.IsPrimitive(baseName, dialect))
            {
                if (char.IsLower(baseName[0]))
                {
                    throw Error(number, $"unknown primitive type '{baseName}'");
                }

                // genmsg's shorthand: a bare Header is std_msgs/Header. rosidl has none: it is this package's.
                package = dialect == RosDialect.Ros1 && baseName == "Header" ? "std_msgs" : this.package;
            }

            int? stringBound = null;
            if (match.Groups["bound"].Success)
            {
                if (package is not null || !Primitives.IsString(baseName) || dialect == RosDialect.Ros1)
                {
                    throw Error(number, $"'{text}': only ROS 2 strings have a bound (string<=N)");
                }

                stringBound = PositiveInteger(match.Groups["bound"].Value) ?? throw Error(number, $"malformed string bound in '{text}'");
            }

            ArrayKind array = ArrayKind.None;
            int? length = null;
            if (match.Groups["array"].Success)
            {
                string bound = match.Groups["array"].Value.Trim();
                if (bound.Length == 0)
                {
                    array = ArrayKind.Unbounded;
                }
                else if (bound.StartsWith("<=", StringComparison.Ordinal))
                {
                    if (dialect == RosDialect.Ros1)
                    {
                        throw Error(number, $"'{text}': bounded arrays are ROS 2 only");
                    }

                    array = ArrayKind.Bounded;
                    length = PositiveInteger(bound.Substring(2)) ?? throw Error(number, $"malformed array bound in '{text}'");
                }
                else
                {
                    array = ArrayKind.Fixed;
                    length = PositiveInteger(bound) ?? throw Error(number, $"malformed array bound in '{text}'");
                }
            }

            return new FieldType(package, baseName, stringBound, array, length);
        }

        /// <summary>The comment lines gathered for the next member, which take them.</summary>
        private string? TakePending()
        {
            string? doc = pending.Count == 0 ? null : string.Join("\n", pending);
            pending.Clear();
            return doc;
        }

        private void TakeHeader()
        {
            if (pending.Count > 0)
            {
                header = header is null ? string.Join("\n", pending) : header + "\n" + string.Join("\n", pending);
                pending.Clear();
            }
        }

        private MessageDefinitionException Error(int line, string problem) => new(file, line, problem);

        private static int? PositiveInteger(string text) =>
            int.TryParse(text.Trim(), NumberStyles.None, CultureInfo.InvariantCulture, out int value) && value > 0 ? value : null;

        private static int IndexOfWhitespace(string text)
        {
            for (int i = 0; i < text.Length; i++)
            {
                if (char.IsWhiteSpace(text[i]))
                {
                    return i;
                }
            }

            return -1;
        }

        /// <summary>A comment's text: one leading space (the one after '#') and trailing space dropped.</summary>
        private static string CommentText(string text)
        {
            text = text.TrimEnd();
            return text.StartsWith(" ", StringComparison.Ordinal) ? text.Substring(1) : text;
        }
    }
}
