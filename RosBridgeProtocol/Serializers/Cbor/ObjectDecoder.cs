namespace RosSharp.RosBridgeClient.Serializers.Cbor;

using System;
using System.Collections.Generic;
using System.Formats.Cbor;
using RosSharp.RosBridgeProtocol.Buffers;

/// <summary>
/// A message class (or any plain class the decoder takes, see <see cref="CborDecoders"/>), from a
/// CBOR map: made with its parameterless constructor, as both serializers make it, so missing
/// fields keep their defaults; each key sets the member of that name (Newtonsoft also matches
/// names case-insensitively, after exact matches); unknown keys are skipped, as both skip them.
/// </summary>
internal sealed class ObjectDecoder<T> : CborDecoder<T?>
    where T : class, new()
{
    private MemberDecoder[] members = Array.Empty<MemberDecoder>();
    private Dictionary<string, MemberDecoder> caseless = new(StringComparer.OrdinalIgnoreCase);

    /// <summary>Set once, after the members' own decoders exist (a type may nest itself).</summary>
    public void Complete(MemberDecoder[] decoders)
    {
        var byName = new Dictionary<string, MemberDecoder>(StringComparer.OrdinalIgnoreCase);
        foreach (MemberDecoder member in decoders)
        {
            byName[member.Name] = member;
        }

        members = decoders;
        caseless = byName;
    }

    public override T? Read(CborReader reader, bool ignoreCase, int depth)
    {
        SkipAnnotations(reader);
        if (reader.PeekState() != CborReaderState.StartMap)
        {
            return IsNull(reader) ? null : throw new CborMismatchException($"The CBOR value is not a map for {typeof(T).Name}.");
        }

        if (depth >= CborDecoders.MaxDepth)
        {
            throw new CborMismatchException("The CBOR map is nested too deep to read directly.");
        }

        reader.ReadStartMap();
        var target = new T();
        int next = 0;
        while (reader.PeekState() != CborReaderState.EndMap)
        {
            ReadOnlySpan<byte> key = reader.ReadDefiniteLengthTextStringBytes().Span;
            MemberDecoder? member = Find(key, ref next, ignoreCase);
            if (member is null)
            {
                reader.SkipValue();
            }
            else
            {
                member.Read(target, reader, ignoreCase, depth + 1);
            }
        }

        reader.ReadEndMap();
        return target;
    }

    // rosbridge writes fields in definition order, so the member after the last one matched is tried first.
    private MemberDecoder? Find(ReadOnlySpan<byte> key, ref int next, bool ignoreCase)
    {
        MemberDecoder[] all = members;
        for (int i = 0; i < all.Length; i++)
        {
            int index = (next + i) % all.Length;
            if (key.SequenceEqual(all[index].Utf8Name))
            {
                next = index + 1;
                return all[index];
            }
        }

        return ignoreCase && caseless.TryGetValue(Utf8Text.Decode(key), out MemberDecoder? member) ? member : null;
    }
}
