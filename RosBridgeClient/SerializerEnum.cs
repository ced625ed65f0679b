namespace RosSharp.RosBridgeClient;

/// <summary>The built-in serializers, as ROS# names them in <see cref="RosSocket"/>'s constructor.</summary>
#pragma warning disable CA1707 // ROS#'s own member name.
public enum SerializerEnum
{
    /// <summary>System.Text.Json (<see cref="Serializers.MicrosoftSerializer"/>), the default.</summary>
    Microsoft,

    /// <summary>Newtonsoft.Json (<see cref="Serializers.NewtonsoftSerializer"/>).</summary>
    Newtonsoft_JSON,
}
#pragma warning restore CA1707
