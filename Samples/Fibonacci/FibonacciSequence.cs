namespace RosSharp.Samples.Fibonacci;

using System.Collections.Generic;

/// <summary>
/// The arithmetic of the Fibonacci action, shared by both dialects and both API faces: which
/// orders are valid, and the sequence itself. Order <c>n</c> yields <c>n + 1</c> terms, 0, 1, 1, 2, …
/// </summary>
public static class FibonacciSequence
{
    /// <summary>The largest order whose last term fits <c>int32</c> (1,836,311,903); the next term would overflow.</summary>
    public const int MaxOrder = 46;

    /// <summary>The refusal for an order below 1, as the reference server logs it.</summary>
    public const string OrderTooSmall = "Cannot generate fibonacci sequence of order less than 1.";

    /// <summary>Why a goal of an order above <see cref="MaxOrder"/> is aborted when it gets there.</summary>
    public const string OrderTooLarge = "Cannot generate fibonacci sequence of order greater than 46: its next term would overflow int32.";

    /// <summary>
    /// Why <paramref name="order"/> is refused, or <c>null</c> when it is accepted. Orders above
    /// <see cref="MaxOrder"/> are accepted, as the reference accepts them: the goal runs (and can
    /// be canceled) until its next term would overflow, and is aborted there with the terms so far.
    /// </summary>
    public static string? Refusal(int order) => order < 1 ? OrderTooSmall : null;

    /// <summary>The first two terms, where every sequence starts.</summary>
    public static List<int> Start() => new() { 0, 1 };

    /// <summary>Appends the next term to <paramref name="sequence"/>, which holds at least two.</summary>
    /// <exception cref="System.OverflowException">The next term does not fit <c>int32</c>.</exception>
    public static void AddNext(List<int> sequence) => sequence.Add(checked(sequence[sequence.Count - 1] + sequence[sequence.Count - 2]));

    /// <summary>Appends the next term, unless it would overflow <c>int32</c>: then it returns <c>false</c> and changes nothing.</summary>
    public static bool TryAddNext(List<int> sequence)
    {
        long next = (long)sequence[sequence.Count - 1] + sequence[sequence.Count - 2];
        if (next > int.MaxValue)
        {
            return false;
        }

        sequence.Add((int)next);
        return true;
    }

    /// <summary>The whole sequence of <paramref name="order"/> (1 to <see cref="MaxOrder"/>).</summary>
    public static int[] Of(int order)
    {
        List<int> sequence = Start();
        for (int i = 1; i < order; i++)
        {
            AddNext(sequence);
        }

        return sequence.ToArray();
    }
}
