// The public types that moved to RosSharp.RosBridgeProtocol keep their names and namespaces; these
// forwards send a program built against an earlier RosSharp.RosBridgeClient, which looked for
// them here, to where they are now.
using System.Runtime.CompilerServices;
using RosSharp.RosBridgeClient.Operations;
using RosSharp.RosBridgeClient.Serializers;

[assembly: TypeForwardedTo(typeof(ActionAdvertisement))]
[assembly: TypeForwardedTo(typeof(ActionCancelRequest))]
[assembly: TypeForwardedTo(typeof(ActionFeedbackMessage))]
[assembly: TypeForwardedTo(typeof(ActionGoalRequest))]
[assembly: TypeForwardedTo(typeof(ActionResultMessage))]
[assembly: TypeForwardedTo(typeof(ActionUnadvertisement))]
[assembly: TypeForwardedTo(typeof(Advertisement))]
[assembly: TypeForwardedTo(typeof(AuthTime))]
[assembly: TypeForwardedTo(typeof(Authentication))]
[assembly: TypeForwardedTo(typeof(FragmentMessage))]
[assembly: TypeForwardedTo(typeof(Publication))]
[assembly: TypeForwardedTo(typeof(ServiceAdvertisement))]
[assembly: TypeForwardedTo(typeof(ServiceCall))]
[assembly: TypeForwardedTo(typeof(ServiceResponse))]
[assembly: TypeForwardedTo(typeof(ServiceUnadvertisement))]
[assembly: TypeForwardedTo(typeof(SetLevel))]
[assembly: TypeForwardedTo(typeof(StatusMessage))]
[assembly: TypeForwardedTo(typeof(Subscription))]
[assembly: TypeForwardedTo(typeof(Unadvertisement))]
[assembly: TypeForwardedTo(typeof(Unsubscription))]
[assembly: TypeForwardedTo(typeof(FieldKind))]
[assembly: TypeForwardedTo(typeof(ISerializer))]
[assembly: TypeForwardedTo(typeof(IncomingMessage))]
[assembly: TypeForwardedTo(typeof(MessagePayload))]
[assembly: TypeForwardedTo(typeof(MicrosoftSerializer))]
[assembly: TypeForwardedTo(typeof(NewtonsoftSerializer))]
[assembly: TypeForwardedTo(typeof(RawJson))]
[assembly: TypeForwardedTo(typeof(RosSerializationException))]
