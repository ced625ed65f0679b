namespace RosSharp.Tests.Bridge;

using System;
using RosSharp.Bridge;
using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.Operations;
using RosSharp.RosBridgeClient.Serializers;
using Xunit;

/// <summary>
/// The bridge's memory of accepted auths, on a clock the test moves: an auth is good once, it is
/// forgotten when it would be refused anyway, and a full table refuses new auths.
/// </summary>
[TestKind(Kind.Unit)]
public class AuthenticationReplayTests
{
    private const string Secret = "a secret only the tests share";
    private static readonly TimeSpan Skew = TimeSpan.FromSeconds(5);
    private readonly ManualClock clock = new(DateTimeOffset.FromUnixTimeSeconds(1_800_000_000));

    [Fact]
    public void An_auth_is_accepted_once_and_its_copy_refused_while_its_time_is_good()
    {
        var check = new AuthenticationCheck(Secret, Skew, clock);
        Authentication auth = At(clock.Now, "r1");

        Assert.Null(Check(check, auth));
        clock.Now = clock.Now.AddSeconds(5);
        Assert.Equal("auth: already used (the same client, rand and t were accepted before)", Check(check, auth));
        Assert.Null(Check(check, At(clock.Now, "r2")));
        Assert.Null(Check(check, Create("another client", "r1", clock.Now.AddSeconds(-5), clock.Now.AddMinutes(1))));
    }

    [Fact]
    public void An_entry_is_forgotten_once_its_t_is_too_far_from_the_clock_and_its_copy_is_then_refused_for_that()
    {
        var check = new AuthenticationCheck(Secret, Skew, clock);
        Authentication auth = At(clock.Now, "r1");
        Assert.Null(Check(check, auth));
        Assert.Equal(1, check.Remembered);

        clock.Now = clock.Now.AddSeconds(6);
        Assert.Null(Check(check, At(clock.Now, "r2")));

        Assert.Equal(1, check.Remembered);
        Assert.Equal("auth: 't' is too far from the bridge's clock", Check(check, auth));
    }

    [Fact]
    public void An_entry_is_forgotten_when_its_end_passes_if_that_comes_first()
    {
        var check = new AuthenticationCheck(Secret, Skew, clock);
        Assert.Null(Check(check, Create("client", "r1", clock.Now, clock.Now.AddSeconds(2))));

        clock.Now = clock.Now.AddSeconds(2);
        Assert.Null(Check(check, At(clock.Now, "r2")));

        Assert.Equal(1, check.Remembered);
    }

    [Fact]
    public void A_full_table_refuses_new_auths_and_still_refuses_the_copies_it_holds_until_they_expire()
    {
        var check = new AuthenticationCheck(Secret, Skew, clock, capacity: 2);
        Authentication first = At(clock.Now, "r1");
        Assert.Null(Check(check, first));
        Assert.Null(Check(check, At(clock.Now, "r2")));

        Assert.Equal("auth: the bridge remembers 2 recent auths and is full; try again in a few seconds", Check(check, At(clock.Now, "r3")));
        Assert.Equal("auth: already used (the same client, rand and t were accepted before)", Check(check, first));
        Assert.Equal(2, check.Remembered);

        clock.Now = clock.Now.AddSeconds(6);
        Assert.Null(Check(check, At(clock.Now, "r3")));
        Assert.Equal(1, check.Remembered);
    }

    [Theory]
    [InlineData("1800000000", "1800000060")]
    [InlineData("1800000000.75", "1800000060.5")]
    [InlineData("{\"secs\":1800000000,\"nsecs\":750000000}", "{\"secs\":1800000060,\"nsecs\":0}")]
    [InlineData("{\"sec\":1800000000,\"nanosec\":750000000}", "{\"sec\":1800000060,\"nanosec\":0}")]
    public void Times_as_whole_or_fractional_seconds_and_as_the_object_forms_of_earlier_clients_are_read_as_their_whole_seconds(string t, string end)
    {
        var check = new AuthenticationCheck(Secret, Skew, clock);
        string mac = RosAuthentication.ComputeMac(Secret, "client", "bridge", "r" + t.Length, 1_800_000_000, "user", 1_800_000_060);

        Assert.Null(Check(check, $$"""{"op":"auth","mac":"{{mac}}","client":"client","dest":"bridge","rand":"r{{t.Length}}","t":{{t}},"level":"user","end":{{end}}}"""));
    }

    [Fact]
    public void A_time_that_is_not_a_number_of_seconds_is_refused_saying_so()
    {
        var check = new AuthenticationCheck(Secret, Skew, clock);

        Assert.Equal("auth: 't' and 'end' must be seconds since the Unix epoch", Check(check, """{"op":"auth","mac":"m","client":"client","dest":"bridge","rand":"r","t":"1800000000","level":"user","end":1800000060}"""));
    }

    private static Authentication At(DateTimeOffset t, string rand) => Create("client", rand, t, t.AddMinutes(1));

    private static Authentication Create(string client, string rand, DateTimeOffset t, DateTimeOffset end) =>
        RosAuthentication.Create(Secret, client, "bridge", "user", rand, t, end);

    private static string? Check(AuthenticationCheck check, Authentication auth) =>
        Check(check, System.Text.Encoding.UTF8.GetString(MicrosoftSerializer.Instance.Serialize(auth)));

    private static string? Check(AuthenticationCheck check, string json)
    {
        IncomingMessage message = MicrosoftSerializer.Instance.Parse(System.Text.Encoding.UTF8.GetBytes(json));
        return check.Refusal(new OperationReader(message, "auth"), message);
    }

    private sealed class ManualClock : TimeProvider
    {
        public ManualClock(DateTimeOffset now)
        {
            Now = now;
        }

        public DateTimeOffset Now { get; set; }

        public override DateTimeOffset GetUtcNow() => Now;
    }
}
