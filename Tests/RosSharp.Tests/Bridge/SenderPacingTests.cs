namespace RosSharp.Tests.Bridge;

using System;
using System.Threading;
using System.Threading.Tasks;
using Microsoft.Extensions.Time.Testing;
using RosSharp.Bridge;
using Xunit;

// The sender's side of backpressure: only what a sender's own dispatch queues past a receiver's
// high-water mark makes that sender wait, and it waits no longer than the receiver needs to
// come down or the bound allows.
[TestKind(Kind.Unit)]
public class SenderPacingTests
{
    private static readonly TimeSpan Bound = TimeSpan.FromSeconds(1);

    private readonly FakeTimeProvider clock = new();
    private readonly RecordingLoggerProvider log = new();
    private readonly SendQueue receiver = new(maxBytes: 100);

    [Fact(Timeout = 10_000)]
    public async Task A_receiver_backed_up_by_the_dispatch_holds_the_sender_until_its_queue_comes_down()
    {
        SenderPacing sender = Pacing(Bound);
        BackUp();

        SenderPacing.Queued(2, receiver); // queued outside any dispatch: nobody's to pace
        Assert.False(sender.MustWait);
        using (sender.BeginDispatch())
        {
            SenderPacing.Queued(2, receiver);
            SenderPacing.Queued(2, receiver);
        }

        Assert.True(sender.MustWait);
        Task waiting = sender.WaitForReceiversAsync(CancellationToken.None).AsTask();
        Assert.False(waiting.IsCompleted);

        Assert.True(receiver.TryDequeue(out _));
        await waiting.WaitAsync(TimeSpan.FromSeconds(5));
        Assert.False(sender.MustWait);
    }

    [Fact(Timeout = 10_000)]
    public async Task A_receiver_that_does_not_come_down_within_the_bound_is_given_up_on()
    {
        SenderPacing sender = Pacing(Bound);
        BackUp();
        using (sender.BeginDispatch())
        {
            SenderPacing.Queued(2, receiver);
        }

        Task waiting = sender.WaitForReceiversAsync(CancellationToken.None).AsTask();
        clock.Advance(Bound - TimeSpan.FromMilliseconds(1));
        Assert.False(waiting.IsCompleted);
        clock.Advance(TimeSpan.FromMilliseconds(1));
        await waiting.WaitAsync(TimeSpan.FromSeconds(5));

        // Given up on: a next dispatch does not wait for it again until it has come down.
        Assert.False(receiver.NeedsRoom);
        using (sender.BeginDispatch())
        {
            SenderPacing.Queued(2, receiver);
        }

        Assert.False(sender.MustWait);
    }

    [Fact]
    public void A_zero_wait_never_paces_and_what_another_thread_queues_meanwhile_does_not_pace_the_sender()
    {
        SenderPacing unpaced = Pacing(TimeSpan.Zero);
        BackUp();
        using (unpaced.BeginDispatch())
        {
            SenderPacing.Queued(2, receiver);
        }

        Assert.False(unpaced.MustWait);

        SenderPacing sender = Pacing(Bound);
        using (sender.BeginDispatch())
        {
            // A thread of its own, joined inside the dispatch: the queuing surely overlaps it.
            var elsewhere = new Thread(() => SenderPacing.Queued(2, receiver));
            elsewhere.Start();
            Assert.True(elsewhere.Join(TimeSpan.FromSeconds(5)));
        }

        Assert.False(sender.MustWait);
    }

    [Theory]
    [InlineData("{\"op\":\"call_service\",\"service\":\"/s\"}", true)]
    [InlineData("{\"id\":\"1\",\"args\":{\"op\":\"publish\"},\"op\":\"send_action_goal\"}", true)]
    [InlineData("{\"op\":\"cancel_action_goal\"}", true)]
    [InlineData("{\"op\":\"service_response\"}", true)]
    [InlineData("{\"op\":\"action_result\"}", true)]
    [InlineData("{\"msg\":{\"op\":\"call_service\"},\"op\":\"publish\"}", false)]
    [InlineData("{\"op\":\"action_feedback\"}", false)]
    [InlineData("{\"op\":\"fragment\"}", false)]
    [InlineData("{\"op\":\"advertise\"}", false)]
    [InlineData("{\"op\":5}", false)]
    [InlineData("{\"op\":\"call_serv", false)]
    [InlineData("[\"call_service\"]", false)]
    public void Only_calls_responses_goals_results_and_cancels_pass_a_wait(string message, bool passes) =>
        Assert.Equal(passes, SenderPacing.PassesPacing(System.Text.Encoding.UTF8.GetBytes(message)));

    [Fact(Timeout = 10_000)]
    public async Task What_is_held_behind_a_wait_is_dispatched_in_order_once_it_ends_and_one_that_backs_a_receiver_up_again_holds_the_rest()
    {
        SenderPacing sender = Pacing(Bound);
        BackUp();
        using (sender.BeginDispatch())
        {
            SenderPacing.Queued(2, receiver);
        }

        sender.StartWaitIfDue(CancellationToken.None);
        Assert.True(sender.IsPaced);
        Assert.True(sender.Holds("{\"op\":\"publish\"}"u8));
        Assert.False(sender.Holds("{\"op\":\"call_service\"}"u8));
        sender.Hold(Encoding("first"));
        sender.Hold(Encoding("second"));
        sender.Hold(Encoding("third"));
        Assert.False(sender.CanRelease);

        var dispatched = new System.Collections.Generic.List<string>();
        Assert.True(receiver.TryDequeue(out _)); // down to its low-water mark: the wait ends
        await sender.Pending!.WaitAsync(TimeSpan.FromSeconds(5));
        await sender.ReleaseAsync(
            m =>
            {
                string text = System.Text.Encoding.UTF8.GetString(m.Span);
                dispatched.Add(text);
                if (text == "second")
                {
                    BackUp();
                    SenderPacing.Queued(2, receiver); // the second backs it up again
                }
            },
            CancellationToken.None);

        Assert.Equal(new[] { "first", "second" }, dispatched);
        Assert.True(sender.IsPaced);
        Assert.True(sender.HoldsAny);

        Assert.True(receiver.TryDequeue(out _));
        await sender.ReleaseAsync(m => dispatched.Add(System.Text.Encoding.UTF8.GetString(m.Span)), CancellationToken.None).AsTask().WaitAsync(TimeSpan.FromSeconds(5));
        Assert.Equal(new[] { "first", "second", "third" }, dispatched);
        Assert.False(sender.IsPaced);
        Assert.False(sender.HoldsAny);

        static byte[] Encoding(string text) => System.Text.Encoding.UTF8.GetBytes(text);
    }

    [Fact]
    public void Holding_past_the_bound_asks_the_read_loop_to_stop_reading()
    {
        SenderPacing sender = Pacing(Bound);
        sender.Hold(new byte[60]);
        Assert.False(sender.MustRelease);
        sender.Hold(new byte[60]);
        Assert.True(sender.MustRelease);
    }

    // 60 of 100 bytes: past the high-water mark.
    private void BackUp() => receiver.EnqueueDroppable(new byte[60], new SendQueue.Lane());

    private SenderPacing Pacing(TimeSpan wait) => new(number: 1, wait, clock, log.CreateLogger("bridge"), maxHeldBytes: 100);
}
