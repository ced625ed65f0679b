namespace RosSharp.RosBridgeClient;

using System;
using System.Threading;
using System.Threading.Tasks;
using RosSharp.RosBridgeClient.Internal;
using RosSharp.RosBridgeClient.Operations;
using RosSharp.RosBridgeClient.Serializers;

// Services: calls made from here, and services offered from here.
public sealed partial class RosSocket
{
    private readonly Registry<PendingCall> pendingCalls = new();
    private readonly Registry<ServiceProvider> services = new();

    /// <summary>Number of service calls awaiting a response; finished calls are removed at once.</summary>
    public int PendingServiceCalls => pendingCalls.Count;

    /// <summary>
    /// Calls <paramref name="service"/> and returns its response. Fails with a
    /// <see cref="RosServiceException"/> when the bridge fails the call (<c>result: false</c>; a
    /// provider's own refusal passes rosbridge as a response of defaults), a
    /// <see cref="RosTimeoutException"/> after <paramref name="timeout"/>
    /// (<see cref="RosSocketOptions.ServiceCallTimeout"/> unless given), and a
    /// <see cref="RosConnectionException"/> if the connection ends first.
    /// </summary>
    public Task<TResponse> CallServiceAsync<TRequest, TResponse>(string service, TRequest request, TimeSpan? timeout = null, CancellationToken cancellationToken = default)
        where TRequest : Message
        where TResponse : Message =>
        CallAsync<TRequest, TResponse>(NextId("call_service", service), service, request, timeout, cancellationToken);

    /// <summary>
    /// A round trip to the bridge: completes once the bridge has answered a call sent after
    /// everything this socket queued before, so it has processed those — for example an
    /// <c>advertise_action</c> that another client's goal must not overtake. It calls a service
    /// nobody offers, which rosbridge refuses at once.
    /// </summary>
    /// <exception cref="RosTimeoutException">The bridge did not answer within <paramref name="timeout"/> (5 s unless given).</exception>
    public async Task PingAsync(TimeSpan? timeout = null, CancellationToken cancellationToken = default)
    {
        try
        {
            await CallServiceAsync<EmptyMessage, EmptyMessage>("/rossharp/ping/" + Guid.NewGuid().ToString("N"), new EmptyMessage(), timeout ?? TimeSpan.FromSeconds(5), cancellationToken).ConfigureAwait(false);
        }
        catch (RosServiceException)
        {
            // The expected answer: the call was refused, and so every earlier message was handled.
        }
    }

    /// <summary>
    /// Calls <paramref name="service"/>, as ROS# does, and hands the response to
    /// <paramref name="handler"/> off the receive loop. A failure or timeout is logged.
    /// </summary>
    /// <returns>The call's id, as sent in <c>call_service</c>.</returns>
    public string CallService<TRequest, TResponse>(string service, ServiceResponseHandler<TResponse> handler, TRequest request)
        where TRequest : Message
        where TResponse : Message
    {
        if (handler is null)
        {
            throw new ArgumentNullException(nameof(handler));
        }

        string id = NextId("call_service", service);
        Task<TResponse> call = CallAsync<TRequest, TResponse>(id, service, request, null, CancellationToken.None);
        _ = call.ContinueWith(
            t =>
            {
                if (t.Status == TaskStatus.RanToCompletion)
                {
                    try
                    {
                        handler(t.Result);
                    }
#pragma warning disable CA1031 // A user handler may throw anything; log it.
                    catch (Exception e)
#pragma warning restore CA1031
                    {
                        log.Error($"The response handler of service {service} threw.", e);
                    }
                }
                else
                {
                    log.Error($"Call {id} to service {service} failed: {t.Exception?.GetBaseException().Message}");
                }
            },
            CancellationToken.None,
            TaskContinuationOptions.None,
            TaskScheduler.Default);
        return id;
    }

    private async Task<TResponse> CallAsync<TRequest, TResponse>(string id, string service, TRequest request, TimeSpan? timeout, CancellationToken cancellationToken)
        where TRequest : Message
        where TResponse : Message
    {
        RequireName(service, nameof(service));
        TimeSpan limit = timeout ?? options.ServiceCallTimeout;
        var call = new PendingCall(service);
        // Registered before sending, so a response can never arrive before its call is known.
        pendingCalls.Set(id, call);
        try
        {
            await SendRaw(serializer.Serialize(new ServiceCall { id = id, service = service, args = request }), track: false, wanted: () => pendingCalls.Contains(id)).ConfigureAwait(false);
            using var wait = CancellationTokenSource.CreateLinkedTokenSource(cancellationToken);
            wait.CancelAfter(limit);
            IncomingMessage response;
            try
            {
                await Waits.WaitAsync(call.Response.Task, wait.Token).ConfigureAwait(false);
                response = await call.Response.Task.ConfigureAwait(false);
            }
            catch (OperationCanceledException)
            {
                if (call.Response.Task.IsCompletedSuccessfully)
                {
                    // Given up on as the response came: nobody reads it, so its hold goes back.
                    call.Response.Task.Result.Release();
                }

                if (!cancellationToken.IsCancellationRequested)
                {
                    throw new RosTimeoutException($"Service {service} did not answer within {limit.TotalSeconds:0.###} s (call {id}).");
                }

                throw;
            }

            try
            {
                return ReadResponse<TResponse>(service, response);
            }
            finally
            {
                response.Release();
            }
        }
        finally
        {
            pendingCalls.Remove(id);
        }
    }

    private static TResponse ReadResponse<TResponse>(string service, IncomingMessage response)
    {
        MessagePayload? values = response.GetPayload("values");
        if (response.GetBoolean("result") != true)
        {
            throw new RosServiceException(service, values?.AsString() ?? values?.GetRawText() ?? "no reason given");
        }

        if (values is null || values.Kind != FieldKind.Object)
        {
            throw new RosServiceException(service, "the response has no 'values' object");
        }

        return values.Deserialize<TResponse>();
    }

    /// <summary>Offers <paramref name="service"/> through the bridge; <paramref name="handler"/> answers each call, one at a time, off the receive loop.</summary>
    /// <returns>The service name, which <see cref="UnadvertiseService"/> takes.</returns>
    public string AdvertiseService<TRequest, TResponse>(string service, ServiceCallHandler<TRequest, TResponse> handler)
        where TRequest : Message
        where TResponse : Message
    {
        if (handler is null)
        {
            throw new ArgumentNullException(nameof(handler));
        }

        return AdvertiseService<TRequest, TResponse>(service, (request, _) =>
        {
            bool ok = handler(request, out TResponse response);
            return Task.FromResult(ok ? response : null);
        });
    }

    /// <summary>
    /// Offers <paramref name="service"/> with an asynchronous handler. A <c>null</c> response or an
    /// exception answers the call with <c>result: false</c> and an empty <c>values</c> object, and
    /// logs the reason: rosbridge lets no error text through to the caller (it drops a string
    /// <c>values</c> and ignores <c>result: false</c>), so its caller gets a response of defaults.
    /// </summary>
    /// <returns>The service name, which <see cref="UnadvertiseService"/> takes.</returns>
    public string AdvertiseService<TRequest, TResponse>(string service, Func<TRequest, CancellationToken, Task<TResponse?>> handler)
        where TRequest : Message
        where TResponse : Message
    {
        RequireName(service, nameof(service));
        if (handler is null)
        {
            throw new ArgumentNullException(nameof(handler));
        }

        string type = Message.GetRosMessageName<TRequest>();
        // Calls of one service are answered one at a time, in order: each starts when the one
        // before has been answered. A chain of tasks rather than a queue of blocking work items,
        // so an awaiting handler holds no thread while it awaits.
        var order = new object();
        Task answered = Task.CompletedTask;
        services.Set(service, new ServiceProvider(type, (id, args) =>
        {
            // Held from the receive loop until AnswerCallAsync has read it.
            args?.Retain();
            lock (order)
            {
                // Not ExecuteSynchronously: the handler never runs on the receive loop.
                answered = answered.ContinueWith(
                    _ => AnswerCallAsync(service, id, args, handler),
                    CancellationToken.None,
                    TaskContinuationOptions.None,
                    TaskScheduler.Default).Unwrap();
            }
        }));
        Announce("advertise_service:" + service, new ServiceAdvertisement { type = type, service = service });
        return service;
    }

    /// <summary>Withdraws a service offered with <c>AdvertiseService</c>.</summary>
    public void UnadvertiseService(string service)
    {
        if (services.TryRemove(service, out _))
        {
            Withdraw("advertise_service:" + service);
            _ = Send(new ServiceUnadvertisement { service = service }, track: false);
        }
    }

    private async Task AnswerCallAsync<TRequest, TResponse>(string service, string? id, MessagePayload? args, Func<TRequest, CancellationToken, Task<TResponse?>> handler)
        where TRequest : Message
        where TResponse : Message
    {
        object values;
        bool result;
        try
        {
            TRequest request;
            try
            {
                request = args is null || args.Kind == FieldKind.Null
                    ? Activator.CreateInstance<TRequest>()
                    : args.Deserialize<TRequest>();
            }
            finally
            {
                args?.Release();
            }

            // The chain runs one call at a time; awaiting here keeps calls of one service in order.
            TResponse? response = await handler(request, supervisor.Lifetime).ConfigureAwait(false);
            result = response is not null;
            if (!result)
            {
                log.Warn($"Service {service} refused call {id}.");
            }

            values = response ?? (object)new EmptyMessage();
        }
#pragma warning disable CA1031 // The caller must hear of any failure, as result: false.
        catch (Exception e)
#pragma warning restore CA1031
        {
            log.Error($"Service {service} failed to answer call {id}.", e);
            values = new EmptyMessage();
            result = false;
        }

        try
        {
            // rosbridge (ros1 and ros2 service_response.py) reads values whatever result says and
            // drops an answer without an object there, leaving its ROS caller waiting for ever; it
            // ignores result:false and gives the caller the response filled with defaults. An
            // empty object is the one failure that ends the call; the reason stays in this log.
            _ = Send(new ServiceResponse { id = id, service = service, values = values, result = result }, track: false);
        }
        catch (RosConnectionException e)
        {
            log.Warn($"Could not answer call {id} of service {service}: {e.Message}");
        }
    }

    private void FailPendingCalls(RosConnectionException reason) => pendingCalls.RemoveAll(call => call.Response.TrySetException(reason));
}
