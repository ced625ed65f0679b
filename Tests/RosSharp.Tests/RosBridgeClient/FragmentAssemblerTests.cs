namespace RosSharp.Tests.RosBridgeClient;

using System;
using System.Buffers;
using System.Collections.Generic;
using System.Linq;
using System.Text;
using RosSharp.RosBridgeProtocol.Fragments;
using RosSharp.RosBridgeClient.Internal;
using Xunit;

[TestKind(Kind.Unit)]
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
        var results = order.Select(num => Add(assembler, "series", num, Slices.Length, Slices[num])).ToArray();

        Assert.All(results.Take(order.Length - 1), Assert.Null);
        Assert.Equal(string.Concat(Slices), results[^1]);
        Assert.Equal(0, assembler.OpenSeries);
    }

    [Fact]
    public void A_repeated_slice_is_ignored_and_does_not_complete_the_series()
    {
        FragmentAssembler assembler = Create();

        Assert.Null(Add(assembler, "series", 0, 3, "a"));
        Assert.Null(Add(assembler, "series", 0, 3, "a"));
        Assert.Null(Add(assembler, "series", 2, 3, "c"));
        Assert.Null(Add(assembler, "series", 2, 3, "X"));
        Assert.Equal("abc", Add(assembler, "series", 1, 3, "b"));
    }

    [Fact]
    public void A_series_of_one_slice_is_the_whole_text_at_once()
    {
        FragmentAssembler assembler = Create();

        Assert.Equal("whole", Add(assembler, "one", 0, 1, "whole"));
        Assert.Equal(0, assembler.OpenSeries);
    }

    [Fact]
    public void Interleaved_series_are_assembled_apart()
    {
        FragmentAssembler assembler = Create();

        Assert.Null(Add(assembler, "a", 1, 2, "A2"));
        Assert.Null(Add(assembler, "b", 0, 2, "B1"));
        Assert.Equal(2, assembler.OpenSeries);
        Assert.Equal("B1B2", Add(assembler, "b", 1, 2, "B2"));
        Assert.Equal("A1A2", Add(assembler, "a", 0, 2, "A1"));
    }

    [Fact]
    public void A_new_total_under_an_open_id_starts_a_new_series_and_the_old_one_is_dropped_with_a_reason()
    {
        var drops = new List<string>();
        FragmentAssembler assembler = Create(dropped: drops.Add);
        Add(assembler, "0", 0, 3, "a");
        Add(assembler, "0", 1, 3, "b");

        Assert.Null(Add(assembler, "0", 0, 2, "x"));
        Assert.Equal("xy", Add(assembler, "0", 1, 2, "y"));
        Assert.Equal("Dropped the fragment series '0' with 2 of 3 slices: a new series of 2 slices began under its id.", Assert.Single(drops));
        Assert.Equal(0, assembler.OpenSeries);
        Assert.Equal(0, assembler.BufferedBytes);
    }

    [Fact]
    public void A_second_first_slice_under_an_open_id_starts_a_new_series()
    {
        FragmentAssembler assembler = Create();
        Add(assembler, "0", 0, 3, "a");
        Add(assembler, "0", 1, 3, "b");

        Assert.Null(Add(assembler, "0", 0, 3, "x"));
        Assert.Null(Add(assembler, "0", 1, 3, "y"));
        Assert.Equal("xyz", Add(assembler, "0", 2, 3, "z"));
    }

    [Fact]
    public void The_rest_of_a_series_refused_for_its_size_is_swallowed_so_the_next_series_of_its_id_is_whole()
    {
        FragmentAssembler assembler = Create(maxChars: 10);
        Assert.Null(Add(assembler, "0", 0, 4, "1234"));
        Assert.Null(Add(assembler, "0", 1, 4, "5678"));
        Assert.Throws<FormatException>(() => Add(assembler, "0", 2, 4, "9abc"));

        Assert.Null(Add(assembler, "0", 3, 4, "defg"));
        Assert.Equal(0, assembler.OpenSeries);
        Assert.Null(Add(assembler, "0", 0, 2, "AB"));
        Assert.Equal("ABCD", Add(assembler, "0", 1, 2, "CD"));
    }

    [Fact]
    public void The_size_bound_covers_all_open_series_together_and_drops_the_oldest_to_make_room()
    {
        var drops = new List<string>();
        FragmentAssembler assembler = Create(maxChars: 10, dropped: drops.Add);
        Add(assembler, "old", 0, 2, "1234");
        now += TimeSpan.FromSeconds(1);
        Add(assembler, "new", 0, 2, "5678");

        Assert.Null(Add(assembler, "newest", 0, 2, "abcd"));

        Assert.Equal(8, assembler.BufferedBytes);
        Assert.Contains("'old'", Assert.Single(drops), StringComparison.Ordinal);
        Assert.Contains("maximum message size", drops[0], StringComparison.Ordinal);
        Assert.Equal("5678ef", Add(assembler, "new", 1, 2, "ef"));
        Assert.Null(Add(assembler, "old", 1, 2, "x"));
    }

    [Fact]
    public void Empty_slices_count_against_the_size_bound()
    {
        var drops = new List<string>();
        FragmentAssembler assembler = Create(maxChars: 5, dropped: drops.Add);
        for (int num = 0; num < 3; num++)
        {
            Assert.Null(Add(assembler, "first", num, 5, ""));
        }

        now += TimeSpan.FromSeconds(1);
        for (int num = 0; num < 3; num++)
        {
            Assert.Null(Add(assembler, "second", num, 5, ""));
        }

        Assert.Equal(3, assembler.BufferedBytes);
        Assert.Contains("'first' with 3 of 5 slices", Assert.Single(drops), StringComparison.Ordinal);
    }

    [Fact]
    public void An_expired_series_is_reported_as_dropped()
    {
        var drops = new List<string>();
        FragmentAssembler assembler = Create(maxAge: TimeSpan.FromSeconds(30), dropped: drops.Add);
        Add(assembler, "slow", 0, 3, "a");
        now += TimeSpan.FromSeconds(31);

        Add(assembler, "other", 0, 2, "b");

        Assert.Equal("Dropped the fragment series 'slow' with 1 of 3 slices: it was still incomplete after 30 s.", Assert.Single(drops));
    }

    [Fact]
    public void In_arrival_order_a_slice_out_of_turn_is_refused_and_its_series_dropped()
    {
        FragmentAssembler assembler = Create(inArrivalOrder: true);
        Assert.Null(Add(assembler, "s", 0, 3, "a"));

        var error = Assert.Throws<FormatException>(() => Add(assembler, "s", 2, 3, "c"));

        Assert.Contains("slice 2 where slice 1 was due", error.Message, StringComparison.Ordinal);
        Assert.Equal(0, assembler.OpenSeries);
        Assert.Null(Add(assembler, "t", 0, 2, "a"));
        Assert.Equal("ab", Add(assembler, "t", 1, 2, "b"));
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
        Add(assembler, "series", 0, 3, "a");

        Assert.Throws<FormatException>(() => Add(assembler, "series", num, total, "x"));
        Assert.Equal(0, assembler.OpenSeries);
    }

    [Fact]
    public void A_total_larger_than_the_size_bound_is_refused_before_anything_is_kept()
    {
        FragmentAssembler assembler = Create(maxChars: 10);

        Assert.Throws<FormatException>(() => Add(assembler, "series", 0, 11, "x"));
        Assert.Equal(0, assembler.OpenSeries);
    }

    [Fact]
    public void A_series_that_grows_past_the_size_bound_is_refused_and_dropped()
    {
        FragmentAssembler assembler = Create(maxChars: 10);
        Assert.Null(Add(assembler, "series", 0, 3, "12345"));

        var error = Assert.Throws<FormatException>(() => Add(assembler, "series", 1, 3, "678901"));

        Assert.Contains("maximum message size", error.Message, StringComparison.Ordinal);
        Assert.Equal(0, assembler.OpenSeries);
    }

    [Fact]
    public void A_series_exactly_at_the_size_bound_is_accepted()
    {
        FragmentAssembler assembler = Create(maxChars: 10);
        Add(assembler, "series", 0, 2, "12345");

        Assert.Equal("1234567890", Add(assembler, "series", 1, 2, "67890"));
    }

    [Fact]
    public void A_series_older_than_the_age_limit_expires()
    {
        FragmentAssembler assembler = Create(maxAge: TimeSpan.FromSeconds(30));
        Add(assembler, "old", 0, 2, "a");
        now += TimeSpan.FromSeconds(29);
        Add(assembler, "young", 0, 2, "y");

        now += TimeSpan.FromSeconds(2);

        Assert.Null(Add(assembler, "old", 1, 2, "b"));
        Assert.Equal("yz", Add(assembler, "young", 1, 2, "z"));
        // "old" restarted with only its second slice; it is all that is left open.
        Assert.Equal(1, assembler.OpenSeries);
    }

    [Fact]
    public void A_series_within_the_age_limit_completes()
    {
        FragmentAssembler assembler = Create(maxAge: TimeSpan.FromSeconds(30));
        Add(assembler, "series", 0, 2, "a");
        now += TimeSpan.FromSeconds(30);

        Assert.Equal("ab", Add(assembler, "series", 1, 2, "b"));
    }

    [Fact]
    public void Too_many_open_series_drop_the_oldest()
    {
        FragmentAssembler assembler = Create();
        for (int i = 0; i < 64; i++)
        {
            Add(assembler, $"series {i}", 0, 2, "a");
            now += TimeSpan.FromMilliseconds(1);
        }

        Add(assembler, "one more", 0, 2, "a");

        Assert.Equal(64, assembler.OpenSeries);
        Assert.Equal("ab", Add(assembler, "series 1", 1, 2, "b"));
        Assert.Equal("ab", Add(assembler, "one more", 1, 2, "b"));
        Assert.Null(Add(assembler, "series 0", 1, 2, "b"));
    }

    [Fact]
    public void Series_that_claim_a_million_slices_allocate_by_what_arrived_not_by_their_total()
    {
        FragmentAssembler assembler = Create(maxChars: 64L * 1024 * 1024);
        Add(assembler, "warm-up", 0, 1_000_000, "a");

        long before = GC.GetAllocatedBytesForCurrentThread();
        for (int i = 0; i < 1000; i++)
        {
            Add(assembler, $"bomb {i}", 0, 1_000_000, "a");
            Add(assembler, $"bomb {i}", 1, 1_000_000, "b");
        }

        long allocated = GC.GetAllocatedBytesForCurrentThread() - before;

        // Allocated by total, each series would take 8 MB; by arrival, 1000 series take a few hundred bytes each.
        Assert.True(allocated < 4 * 1024 * 1024, $"1000 series of two slices allocated {allocated} bytes");
        Assert.Equal(64, assembler.OpenSeries);
        Assert.Equal(128, assembler.BufferedBytes);
    }

    private static IEnumerable<int[]> Permutations(int[] items) =>
        items.Length <= 1
            ? new[] { items }
            : items.SelectMany(first => Permutations(items.Where(i => i != first).ToArray()).Select(rest => rest.Prepend(first).ToArray()));

    /// <summary>Adds a slice given as text; the whole message, if this completes it, as text again (its rented array returned).</summary>
    private static string? Add(FragmentAssembler assembler, string id, long num, long total, string data)
    {
        if (assembler.Add(id, num, total, Encoding.UTF8.GetBytes(data)) is not { } whole)
        {
            return null;
        }

        string text = Encoding.UTF8.GetString(whole.Rented, 0, whole.Length);
        ArrayPool<byte>.Shared.Return(whole.Rented);
        return text;
    }

    private FragmentAssembler Create(long maxChars = 1_000_000, TimeSpan? maxAge = null, Action<string>? dropped = null, bool inArrivalOrder = false) =>
        new(maxChars, maxAge ?? TimeSpan.FromSeconds(30), () => now, dropped, inArrivalOrder);
}
