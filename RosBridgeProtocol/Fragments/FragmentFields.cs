namespace RosSharp.RosBridgeProtocol.Fragments;

using System;
using System.Globalization;
using RosSharp.RosBridgeClient.Serializers;

/// <summary>
/// The fields of a received <c>fragment</c>, read as the real rosbridge servers write them:
/// fragmentation.py names a message without an id by the integer <c>0</c>, and computes
/// <c>total</c> with Python 3's float division as <c>(len - 1) / size + 1</c>, so it arrives as
/// <c>3.0</c> or, usually, a fraction such as <c>50.99</c> whose integral part is the number of
/// slices (roslibjs floors it too).
/// </summary>
internal readonly record struct FragmentFields(string Id, long Num, long Total, byte[] Data)
{
    /// <summary>
    /// Reads the fields of <paramref name="message"/>; <c>null</c> when they are unusable, with
    /// <paramref name="problem"/> saying why and <paramref name="field"/> naming the field at fault
    /// (<c>id</c>, <c>num</c> or <c>total</c>), so that warnings of one kind can be counted together.
    /// </summary>
    public static FragmentFields? Read(IncomingMessage message, out string? problem, out string? field)
    {
        problem = null;
        field = null;
        string? id = message.KindOf("id") switch
        {
            FieldKind.String => message.GetString("id"),
            FieldKind.Number => message.GetDouble("id") is double n && IsWhole(n) ? n.ToString("R", CultureInfo.InvariantCulture) : null,
            _ => null,
        };
        byte[]? data = message.GetUtf8Slice("data");
        if (id is null || data is null)
        {
            problem = "a fragment needs a string or integer 'id' and a string 'data'";
            field = "id";
            return null;
        }

        double? num = message.GetDouble("num");
        if (num is not double slice || !IsWhole(slice) || slice < 0)
        {
            problem = $"fragment '{id}' has num {Shown(message, "num")}; it must be a whole number from 0";
            field = "num";
            return null;
        }

        double? total = message.GetDouble("total");
        if (total is not double count || !(count >= 1) || double.IsInfinity(count))
        {
            problem = $"fragment '{id}' has total {Shown(message, "total")}; it must be a number of at least 1";
            field = "total";
            return null;
        }

        // Past 2^53 a double no longer counts whole numbers; no series is that long anyway, and the assembler refuses it.
        return new FragmentFields(id, (long)Math.Min(slice, long.MaxValue), (long)Math.Min(Math.Floor(count), long.MaxValue), data);
    }

    private static bool IsWhole(double value) => !double.IsInfinity(value) && Math.Floor(value) == value;

    private static string Shown(IncomingMessage message, string field) =>
        message.GetDouble(field) is double value ? value.ToString("R", CultureInfo.InvariantCulture) : message.KindOf(field).ToString().ToLowerInvariant();
}
