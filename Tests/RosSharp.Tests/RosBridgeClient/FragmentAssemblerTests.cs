namespace RosSharp.Tests.RosBridgeClient;

using System;
using System.Collections.Generic;
using System.Linq;
using RosSharp.RosBridgeClient.Internal;
using Xunit;

public class FragmentAssemblerTests
{
    private static readonly string[] Slices = { "{\"op\":\"publish\",", "\"topic\":\"/t\",", "\"msg\":{\"data\":", "\"héllo ✓\"}}" };

    private DateTime now = new(2024, 1, 1, 0, 0, 0, DateTimeKind.Utc);

    public static TheoryData<int[]> EveryOrder()
    {
        var data = new TheoryData<int[]>();
        foreach (int[] order in Permutations(new[] { 0, 1, 2, 3 }))
        {
            data.Add(order);
        }

        return data;
    }

    [Theory]
    [MemberData(nameof(EveryOrder))]
    public void Slices_in_any_order_make_the_whole_text_on_the_last_one(int[] order)
    {
        FragmentAssembler assembler = Create();
        var results = order.Select(num => assembler.Add("series", num, Slices.Length, Slices[num])).ToArray();

        Assert.All(results.Take(order.Length - 1), Assert.Null);
        Assert.Equal(string.Concat(Slices), results[^1]);
        Assert.Equal(0, assembler.OpenSeries);
    }

    [Fact]
    public void A_repeated_slice_is_ignored_and_does_not_complete_the_series()
    {
        FragmentAssembler assembler = Create();

        Assert.Null(assembler.Add("series", 0, 3, "a"));
        Assert.Null(assembler.Add("series", 0, 3, "a"));
        Assert.Null(assembler.Add("series", 2, 3, "c"));
        Assert.Null(assembler.Add("series", 2, 3, "X"));
        Assert.Equal("abc", assembler.Add("series", 1, 3, "b"));
    }

    [Fact]
    public void A_series_of_one_slice_is_the_whole_text_at_once()
    {
        FragmentAssembler assembler = Create();

        Assert.Equal("whole", assembler.Add("one", 0, 1, "whole"));
        Assert.Equal(0, assembler.OpenSeries);
    }

    [Fact]
    public void Interleaved_series_are_assembled_apart()
    {
        FragmentAssembler assembler = Create();

        Assert.Null(assembler.Add("a", 1, 2, "A2"));
        Assert.Null(assembler.Add("b", 0, 2, "B1"));
        Assert.Equal(2, assembler.OpenSeries);
        Assert.Equal("B1B2", assembler.Add("b", 1, 2, "B2"));
        Assert.Equal("A1A2", assembler.Add("a", 0, 2, "A1"));
    }

    [Fact]
    public void A_series_whose_total_changes_is_refused_and_dropped()
    {
        FragmentAssembler assembler = Create();
        assembler.Add("series", 0, 3, "a");
        assembler.Add("series", 1, 3, "b");

        var error = Assert.Throws<FormatException>(() => assembler.Add("series", 2, 4, "c"));

        Assert.Contains("series", error.Message, StringComparison.Ordinal);
        Assert.Equal(0, assembler.OpenSeries);
        // The slices before the change are gone: the last slice alone does not complete anything.
        Assert.Null(assembler.Add("series", 2, 3, "c"));
    }

    [Theory]
    [InlineData(-1, 3)]
    [InlineData(3, 3)]
    [InlineData(long.MaxValue, 3)]
    [InlineData(0, 0)]
    [InlineData(0, -2)]
    [InlineData(0, long.MaxValue)]
    public void A_slice_numbered_outside_its_series_is_refused(long num, long total)
    {
        FragmentAssembler assembler = Create();
        assembler.Add("series", 0, 3, "a");

        Assert.Throws<FormatException>(() => assembler.Add("series", num, total, "x"));
        Assert.Equal(0, assembler.OpenSeries);
    }

    [Fact]
    public void A_total_larger_than_the_size_bound_is_refused_before_anything_is_kept()
    {
        FragmentAssembler assembler = Create(maxChars: 10);

        Assert.Throws<FormatException>(() => assembler.Add("series", 0, 11, "x"));
        Assert.Equal(0, assembler.OpenSeries);
    }

    [Fact]
    public void A_series_that_grows_past_the_size_bound_is_refused_and_dropped()
    {
        FragmentAssembler assembler = Create(maxChars: 10);
        Assert.Null(assembler.Add("series", 0, 3, "12345"));

        var error = Assert.Throws<FormatException>(() => assembler.Add("series", 1, 3, "678901"));

        Assert.Contains("maximum message size", error.Message, StringComparison.Ordinal);
        Assert.Equal(0, assembler.OpenSeries);
    }

    [Fact]
    public void A_series_exactly_at_the_size_bound_is_accepted()
    {
        FragmentAssembler assembler = Create(maxChars: 10);
        assembler.Add("series", 0, 2, "12345");

        Assert.Equal("1234567890", assembler.Add("series", 1, 2, "67890"));
    }

    [Fact]
    public void A_series_older_than_the_age_limit_expires()
    {
        FragmentAssembler assembler = Create(maxAge: TimeSpan.FromSeconds(30));
        assembler.Add("old", 0, 2, "a");
        now += TimeSpan.FromSeconds(29);
        assembler.Add("young", 0, 2, "y");

        now += TimeSpan.FromSeconds(2);

        Assert.Null(assembler.Add("old", 1, 2, "b"));
        Assert.Equal("yz", assembler.Add("young", 1, 2, "z"));
        // "old" restarted with only its second slice; it is all that is left open.
        Assert.Equal(1, assembler.OpenSeries);
    }

    [Fact]
    public void A_series_within_the_age_limit_completes()
    {
        FragmentAssembler assembler = Create(maxAge: TimeSpan.FromSeconds(30));
        assembler.Add("series", 0, 2, "a");
        now += TimeSpan.FromSeconds(30);

        Assert.Equal("ab", assembler.Add("series", 1, 2, "b"));
    }

    [Fact]
    public void Too_many_open_series_drop_the_oldest()
    {
        FragmentAssembler assembler = Create();
        for (int i = 0; i < 64; i++)
        {
            assembler.Add($"series {i}", 0, 2, "a");
            now += TimeSpan.FromMilliseconds(1);
        }

        assembler.Add("one more", 0, 2, "a");

        Assert.Equal(64, assembler.OpenSeries);
        Assert.Equal("ab", assembler.Add("series 1", 1, 2, "b"));
        Assert.Equal("ab", assembler.Add("one more", 1, 2, "b"));
        Assert.Null(assembler.Add("series 0", 1, 2, "b"));
    }

    private static IEnumerable<int[]> Permutations(int[] items) =>
        items.Length <= 1
            ? new[] { items }
            : items.SelectMany(first => Permutations(items.Where(i => i != first).ToArray()).Select(rest => rest.Prepend(first).ToArray()));

    private FragmentAssembler Create(long maxChars = 1_000_000, TimeSpan? maxAge = null) =>
        new(maxChars, maxAge ?? TimeSpan.FromSeconds(30), () => now);
}
