namespace RosSharp.Tests.Properties;

using System;
using System.Buffers;
using System.Collections.Generic;
using System.Linq;
using System.Text;
using CsCheck;
using RosSharp.RosBridgeProtocol.Fragments;
using Xunit;

/// <summary>
/// Slicing and joining as properties: any text, cut at any size, whose slices arrive in any order,
/// interleaved with another series and with repeats of any slice but the first, is joined to exactly that text on its last
/// new slice and on no earlier one.
/// </summary>
[TestKind(Kind.Unit)]
public class FragmentProperties
{
    private static readonly DateTime Now = new(2024, 1, 1, 0, 0, 0, DateTimeKind.Utc);

    private static readonly Gen<string> LongText = Generators.Text.Array[1, 30].Select(parts => string.Concat(parts));

    [Fact]
    public void Slices_in_any_order_with_repeats_and_another_series_between_them_join_to_the_text()
    {
        Gen<(string Text, List<string> Slices, int[] Order, int[] Repeats)> cases =
            Gen.Select(LongText, Gen.Int[1, 60]).SelectMany((text, size) =>
            {
                List<string> slices = FragmentSlicer.SliceIfLonger(Encoding.UTF8.GetBytes(text), size) ?? new List<string> { text };
                int[] indices = Enumerable.Range(0, slices.Count).ToArray();
                // Slice 0 again is not a repeat: senders reuse an id for their next series, so it starts a new one.
                return Gen.Select(Gen.Shuffle(indices), Gen.Int[Math.Min(1, slices.Count - 1), slices.Count - 1].Array[0, 3], (order, repeats) => (text, slices, order, repeats));
            });

        cases.Sample(
            c =>
            {
                Assert.Equal(c.Text, string.Concat(c.Slices));
                var assembler = new FragmentAssembler(10_000_000, TimeSpan.FromSeconds(30), () => Now);
                var seen = new HashSet<int>();
                string? whole = null;
                for (int i = 0; i < c.Order.Length; i++)
                {
                    int num = c.Order[i];
                    Assert.Null(whole);
                    whole = Add(assembler, "a", num, c.Slices.Count, c.Slices[num]);
                    seen.Add(num);

                    // Between two slices: a repeat of one already given, and a short series of its own.
                    if (i < c.Repeats.Length && c.Repeats[i] > 0 && seen.Contains(c.Repeats[i]) && whole is null)
                    {
                        Assert.Null(Add(assembler, "a", c.Repeats[i], c.Slices.Count, c.Slices[c.Repeats[i]]));
                    }

                    if (whole is null)
                    {
                        Assert.Null(Add(assembler, "b" + i, 0, 2, "{\"x\":"));
                        Assert.Equal("{\"x\":1}", Add(assembler, "b" + i, 1, 2, "1}"));
                    }
                }

                Assert.Equal(c.Text, whole);
                Assert.Equal(0, assembler.OpenSeries);
            },
            iter: 300);
    }

    [Fact]
    public void A_slice_never_splits_a_pair_of_surrogates_and_is_never_shorter_than_asked_but_for_the_last() =>
        Gen.Select(LongText, Gen.Int[1, 60]).Sample(
            (text, size) =>
            {
                List<string>? slices = FragmentSlicer.SliceIfLonger(Encoding.UTF8.GetBytes(text), size);
                if (slices is null)
                {
                    Assert.True(text.Length <= size);
                    return;
                }

                Assert.All(slices, slice => Assert.False(char.IsHighSurrogate(slice[^1]) || char.IsLowSurrogate(slice[0]), $"a slice of {size} splits a pair"));
                Assert.All(slices.Take(slices.Count - 1), slice => Assert.InRange(slice.Length, size, size + 1));
            },
            iter: 300);

    private static string? Add(FragmentAssembler assembler, string id, long num, long total, string data)
    {
        if (assembler.Add(id, num, total, Encoding.UTF8.GetBytes(data)) is not { } joined)
        {
            return null;
        }

        string text = Encoding.UTF8.GetString(joined.Rented, 0, joined.Length);
        ArrayPool<byte>.Shared.Return(joined.Rented);
        return text;
    }
}
