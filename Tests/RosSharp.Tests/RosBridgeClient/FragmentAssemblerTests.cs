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
    public void A_new_total_under_an_open_id_starts_a_new_series_and_the_old_one_is_dropped_with_a_reason()
    {
        var drops = new List<string>();
        FragmentAssembler assembler = Create(dropped: drops.Add);
        assembler.Add("0", 0, 3, "a");
        assembler.Add("0", 1, 3, "b");

        Assert.Null(assembler.Add("0", 0, 2, "x"));
        Assert.Equal("xy", assembler.Add("0", 1, 2, "y"));
        Assert.Equal("Dropped the fragment series '0' with 2 of 3 slices: a new series of 2 slices began under its id.", Assert.Single(drops));
        Assert.Equal(0, assembler.OpenSeries);
        Assert.Equal(0, assembler.BufferedChars);
    }

    [Fact]
    public void A_second_first_slice_under_an_open_id_starts_a_new_series()
    {
        FragmentAssembler assembler = Create();
        assembler.Add("0", 0, 3, "a");
        assembler.Add("0", 1, 3, "b");

        Assert.Null(assembler.Add("0", 0, 3, "x"));
        Assert.Null(assembler.Add("0", 1, 3, "y"));
        Assert.Equal("xyz", assembler.Add("0", 2, 3, "z"));
    }

    [Fact]
    public void The_rest_of_a_series_refused_for_its_size_is_swallowed_so_the_next_series_of_its_id_is_whole()
    {
        FragmentAssembler assembler = Create(maxChars: 10);
        Assert.Null(assembler.Add("0", 0, 4, "1234"));
        Assert.Null(assembler.Add("0", 1, 4, "5678"));
        Assert.Throws<FormatException>(() => assembler.Add("0", 2, 4, "9abc"));

        Assert.Null(assembler.Add("0", 3, 4, "defg"));
        Assert.Equal(0, assembler.OpenSeries);
        Assert.Null(assembler.Add("0", 0, 2, "AB"));
        Assert.Equal("ABCD", assembler.Add("0", 1, 2, "CD"));
    }

    [Fact]
    public void The_size_bound_covers_all_open_series_together_and_drops_the_oldest_to_make_room()
    {
        var drops = new List<string>();
        FragmentAssembler assembler = Create(maxChars: 10, dropped: drops.Add);
        assembler.Add("old", 0, 2, "1234");
        now += TimeSpan.FromSeconds(1);
        assembler.Add("new", 0, 2, "5678");

        Assert.Null(assembler.Add("newest", 0, 2, "abcd"));

        Assert.Equal(8, assembler.BufferedChars);
        Assert.Contains("'old'", Assert.Single(drops), StringComparison.Ordinal);
        Assert.Contains("maximum message size", drops[0], StringComparison.Ordinal);
        Assert.Equal("5678ef", assembler.Add("new", 1, 2, "ef"));
        Assert.Null(assembler.Add("old", 1, 2, "x"));
    }

    [Fact]
    public void Empty_slices_count_against_the_size_bound()
    {
        var drops = new List<string>();
        FragmentAssembler assembler = Create(maxChars: 5, dropped: drops.Add);
        for (int num = 0; num < 3; num++)
        {
            Assert.Null(assembler.Add("first", num, 5, ""));
        }

        now += TimeSpan.FromSeconds(1);
        for (int num = 0; num < 3; num++)
        {
            Assert.Null(assembler.Add("second", num, 5, ""));
        }

        Assert.Equal(3, assembler.BufferedChars);
        Assert.Contains("'first' with 3 of 5 slices", Assert.Single(drops), StringComparison.Ordinal);
    }

    [Fact]
    public void An_expired_series_is_reported_as_dropped()
    {
        var drops = new List<string>();
        FragmentAssembler assembler = Create(maxAge: TimeSpan.FromSeconds(30), dropped: drops.Add);
        assembler.Add("slow", 0, 3, "a");
        now += TimeSpan.FromSeconds(31);

        assembler.Add("other", 0, 2, "b");

        Assert.Equal("Dropped the fragment series 'slow' with 1 of 3 slices: it was still incomplete after 30 s.", Assert.Single(drops));
    }

    [Fact]
    public void In_arrival_order_a_slice_out_of_turn_is_refused_and_its_series_dropped()
    {
        FragmentAssembler assembler = Create(inArrivalOrder: true);
        Assert.Null(assembler.Add("s", 0, 3, "a"));

        var error = Assert.Throws<FormatException>(() => assembler.Add("s", 2, 3, "c"));

        Assert.Contains("slice 2 where slice 1 was due", error.Message, StringComparison.Ordinal);
        Assert.Equal(0, assembler.OpenSeries);
        Assert.Null(assembler.Add("t", 0, 2, "a"));
        Assert.Equal("ab", assembler.Add("t", 1, 2, "b"));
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

    [Fact]
    public void Series_that_claim_a_million_slices_allocate_by_what_arrived_not_by_their_total()
    {
        FragmentAssembler assembler = Create(maxChars: 64L * 1024 * 1024);
        assembler.Add("warm-up", 0, 1_000_000, "a");

        long before = GC.GetAllocatedBytesForCurrentThread();
        for (int i = 0; i < 1000; i++)
        {
            assembler.Add($"bomb {i}", 0, 1_000_000, "a");
            assembler.Add($"bomb {i}", 1, 1_000_000, "b");
        }

        long allocated = GC.GetAllocatedBytesForCurrentThread() - before;

        // Allocated by total, each series would take 8 MB; by arrival, 1000 series take a few hundred bytes each.
        Assert.True(allocated < 4 * 1024 * 1024, $"1000 series of two slices allocated {allocated} bytes");
        Assert.Equal(64, assembler.OpenSeries);
        Assert.Equal(128, assembler.BufferedChars);
    }

    private static IEnumerable<int[]> Permutations(int[] items) =>
        items.Length <= 1
            ? new[] { items }
            : items.SelectMany(first => Permutations(items.Where(i => i != first).ToArray()).Select(rest => rest.Prepend(first).ToArray()));

    private FragmentAssembler Create(long maxChars = 1_000_000, TimeSpan? maxAge = null, Action<string>? dropped = null, bool inArrivalOrder = false) =>
        new(maxChars, maxAge ?? TimeSpan.FromSeconds(30), () => now, dropped, inArrivalOrder);
}
