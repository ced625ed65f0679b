namespace RosSharp.Tests.RosBridgeClient;

using System.Collections.Generic;
using System.Linq;
using RosSharp.RosBridgeProtocol.Fragments;
using RosSharp.RosBridgeClient.Internal;
using Xunit;

[TestKind(Kind.Unit)]
public class FragmentSlicerTests
{
    [Fact]
    public void Slices_are_consecutive_runs_of_the_size_with_a_shorter_last_one_as_in_fragmentation_py()
    {
        List<string> slices = FragmentSlicer.Slice("abcdefghij", 3);

        Assert.Equal(new[] { "abc", "def", "ghi", "j" }, slices);
    }

    [Fact]
    public void A_boundary_never_splits_a_surrogate_pair_and_the_count_stays_the_same()
    {
        // a b [pair] c d [pair] e: both pairs straddle a boundary of size 3 (after the 3rd and the 7th unit).
        string text = "ab\U0001F916cd\U0001F916e";

        List<string> slices = FragmentSlicer.Slice(text, 3);

        Assert.Equal(text, string.Concat(slices));
        Assert.Equal((text.Length + 2) / 3, slices.Count);
        Assert.All(slices, s => Assert.False(char.IsHighSurrogate(s[^1])));
        Assert.All(slices, s => Assert.False(char.IsLowSurrogate(s[0])));
    }

    [Fact]
    public void A_text_no_longer_than_the_size_is_one_slice()
    {
        Assert.Equal(new[] { "abc" }, FragmentSlicer.Slice("abc", 3));
        Assert.Equal(new[] { "abc" }, FragmentSlicer.Slice("abc", 1000).ToArray());
    }
}
