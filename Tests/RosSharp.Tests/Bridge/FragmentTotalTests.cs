namespace RosSharp.Tests.Bridge;

using RosSharp.Bridge;
using Xunit;

/// <summary>A fragment's <c>total</c> as rosbridge writes it: a Python float, so always with a fraction.</summary>
[TestKind(Kind.Unit)]
public class FragmentTotalTests
{
    [Theory]
    [InlineData(3.0, "3.0")]
    [InlineData(50.99, "50.99")]
    [InlineData(1.0, "1.0")]
    [InlineData(1.001, "1.001")]
    public void Totals_are_written_as_Python_writes_floats(double total, string expected)
    {
        Assert.Equal(expected, FragmentWriter.PythonFloat(total));
    }
}
