namespace RosSharp.Bridge.Types;

/// <summary>The request and response of a service type the bridge has a definition for.</summary>
internal sealed record ServiceTypes(MessageConformer Request, MessageConformer Response);
