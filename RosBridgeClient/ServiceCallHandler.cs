namespace RosSharp.RosBridgeClient;

/// <summary>Answers calls to a service advertised with <see cref="RosSocket.AdvertiseService{TRequest, TResponse}(string, ServiceCallHandler{TRequest, TResponse})"/>.</summary>
/// <typeparam name="TRequest">The request type.</typeparam>
/// <typeparam name="TResponse">The response type.</typeparam>
/// <param name="request">The request.</param>
/// <param name="response">The response to send when the handler returns <c>true</c>.</param>
/// <returns>Whether the call succeeded.</returns>
public delegate bool ServiceCallHandler<in TRequest, TResponse>(TRequest request, out TResponse response)
    where TRequest : Message
    where TResponse : Message;
