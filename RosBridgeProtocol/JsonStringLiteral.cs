namespace RosSharp.RosBridgeProtocol;

using System.Text;

/// <summary>
/// Writes a string as a JSON literal the one way both serializers share, so they produce the
/// same bytes: only what JSON requires is escaped (<c>"</c>, <c>\</c> and U+0000–U+001F, the
/// usual short forms where they exist, else <c>\u00xx</c>); every other character, ASCII or not,
/// travels as UTF-8. A lone surrogate, which UTF-8 cannot carry, becomes U+FFFD.
/// </summary>
/// <remarks>
/// The serializers' own escaping differs (System.Text.Json escapes characters outside the BMP,
/// DEL and U+FEFF even with its most relaxed encoder, in upper-case hex; Newtonsoft does not).
/// </remarks>
public static class JsonStringLiteral
{
    private const string Hex = "0123456789abcdef";

    /// <summary>The JSON literal of <paramref name="value"/>, quotes included.</summary>
    public static string Quote(string value)
    {
        int next = FirstToRewrite(value, 0);
        if (next < 0)
        {
            return "\"" + value + "\"";
        }

        var literal = new StringBuilder(value.Length + 16);
        literal.Append('"');
        int copied = 0;
        while (next >= 0)
        {
            // Characters that need nothing are copied in runs: large messages are mostly such runs.
            literal.Append(value, copied, next - copied);
            copied = next + Rewrite(value, next, literal);
            next = FirstToRewrite(value, copied);
        }

        return literal.Append(value, copied, value.Length - copied).Append('"').ToString();
    }

    /// <summary>Whether the literal of <paramref name="value"/> is the value between quotes, nothing escaped (most ids and names): writers can then skip the literal's text.</summary>
    public static bool IsPlain(string value) => FirstToRewrite(value, 0) < 0;

    /// <summary>Appends the JSON form of the character at <paramref name="index"/>; returns how many characters it took.</summary>
    private static int Rewrite(string value, int index, StringBuilder literal)
    {
        char c = value[index];
        switch (c)
        {
            case '"':
                literal.Append("\\\"");
                return 1;
            case '\\':
                literal.Append("\\\\");
                return 1;
            case '\b':
                literal.Append("\\b");
                return 1;
            case '\f':
                literal.Append("\\f");
                return 1;
            case '\n':
                literal.Append("\\n");
                return 1;
            case '\r':
                literal.Append("\\r");
                return 1;
            case '\t':
                literal.Append("\\t");
                return 1;
            case < ' ':
                literal.Append("\\u00").Append(Hex[c >> 4]).Append(Hex[c & 0xF]);
                return 1;
            case >= '\uD800' and <= '\uDBFF' when index + 1 < value.Length && char.IsLowSurrogate(value[index + 1]):
                literal.Append(c).Append(value[index + 1]);
                return 2;
            default:
                // A lone surrogate, which UTF-8 cannot carry.
                literal.Append('\uFFFD');
                return 1;
        }
    }

    private static int FirstToRewrite(string value, int start)
    {
        for (int i = start; i < value.Length; i++)
        {
            char c = value[i];
            if (c < ' ' || c == '"' || c == '\\' || char.IsSurrogate(c))
            {
                return i;
            }
        }

        return -1;
    }
}
