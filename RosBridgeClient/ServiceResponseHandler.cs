namespace RosSharp.RosBridgeClient;

/// <summary>Receives the response of a service call made with <see cref="RosSocket.CallService{TRequest, TResponse}"/>.</summary>
/// <typeparam name="T">The response type.</typeparam>
/// <param name="response">The response.</param>
public delegate void ServiceResponseHandler<in T>(T response)
    where T : Message;
