namespace RosSharp.Tests.Bridge;

using System;
using System.Net;
using System.Net.Security;
using System.Security.Cryptography;
using System.Security.Cryptography.X509Certificates;
using System.Threading.Tasks;
using RosSharp.Bridge;
using RosSharp.RosBridgeClient;
using RosSharp.RosBridgeClient.Protocols;
using RosSharp.Tests.Packaging;
using Xunit;
using Std = RosSharp.RosBridgeClient.MessageTypes.Std;

[TestKind(Kind.Integration)]
public sealed class TlsTests : IDisposable
{
    private const string Password = "test-only password";
    private readonly TemporaryFolder folder = TemporaryFolder.Create("rossharp-tls");
    private readonly string pfxPath;
    private readonly string thumbprint;

    public TlsTests()
    {
        // A fresh self-signed certificate for this test only, written as a password-protected PFX.
        using var key = RSA.Create(2048);
        var request = new CertificateRequest("CN=localhost", key, HashAlgorithmName.SHA256, RSASignaturePadding.Pkcs1);
        var names = new SubjectAlternativeNameBuilder();
        names.AddDnsName("localhost");
        names.AddIpAddress(IPAddress.Loopback);
        request.CertificateExtensions.Add(names.Build());
        request.CertificateExtensions.Add(new X509EnhancedKeyUsageExtension(new OidCollection { new Oid("1.3.6.1.5.5.7.3.1") }, critical: false));
        using X509Certificate2 certificate = request.CreateSelfSigned(DateTimeOffset.UtcNow.AddMinutes(-5), DateTimeOffset.UtcNow.AddDays(1));
        thumbprint = certificate.Thumbprint;
        pfxPath = folder.PathOf("bridge.pfx");
        System.IO.File.WriteAllBytes(pfxPath, certificate.Export(X509ContentType.Pfx, Password));
    }

    [Fact]
    public async Task A_bridge_with_a_certificate_file_serves_wss_and_a_client_that_trusts_it_makes_a_round_trip()
    {
        await using RosBridgeServer bridge = await RosBridgeServer.StartAsync(new RosBridgeServerOptions { Port = 0, CertificatePath = pfxPath, CertificatePassword = Password });
        string topic = Names.Unique("/secure");
        await using RosSocket socket = new(new WebSocketNetProtocol(bridge.Uri) { RemoteCertificateValidationCallback = TrustTestCertificate });
        await Wait.ForAsync(socket.ConnectAsync(), "a wss connection");
        var received = new Inbox<string>();
        socket.Subscribe<Std.String>(topic, m => received.Add(m.data));
        await socket.CaughtUpAsync();

        socket.Publish(socket.Advertise<Std.String>(topic), new Std.String { data = "over TLS" });

        Assert.Equal("wss", bridge.Uri.Scheme);
        Assert.Equal("over TLS", await received.NextAsync());
    }

    [Fact]
    public async Task A_client_refuses_an_untrusted_certificate_by_default_with_a_connection_exception_that_says_so()
    {
        await using RosBridgeServer bridge = await RosBridgeServer.StartAsync(new RosBridgeServerOptions { Port = 0, CertificatePath = pfxPath, CertificatePassword = Password });
        await using RosSocket socket = new(new WebSocketNetProtocol(bridge.Uri));

        RosConnectionException refused = await Assert.ThrowsAsync<RosConnectionException>(() => Wait.ForAsync(socket.ConnectAsync(), "the refused handshake"));

        Assert.Contains("certificate", refused.Message);
    }

    [Fact]
    public async Task The_websocket_sharp_transport_refuses_an_untrusted_certificate_by_default_and_accepts_it_with_the_callback()
    {
        await using RosBridgeServer bridge = await RosBridgeServer.StartAsync(new RosBridgeServerOptions { Port = 0, CertificatePath = pfxPath, CertificatePassword = Password });
        await using RosSocket untrusting = new(new WebSocketSharpProtocol(bridge.Uri));
        await using RosSocket trusting = new(new WebSocketSharpProtocol(bridge.Uri) { RemoteCertificateValidationCallback = TrustTestCertificate });

        await Assert.ThrowsAsync<RosConnectionException>(() => Wait.ForAsync(untrusting.ConnectAsync(), "the refused handshake"));
        await Wait.ForAsync(trusting.ConnectAsync(), "a wss connection over websocket-sharp");
        await trusting.CaughtUpAsync();
    }

    [Fact]
    public async Task A_bridge_given_an_X509Certificate2_serves_wss_too()
    {
        using X509Certificate2 certificate = X509CertificateLoader.LoadPkcs12FromFile(pfxPath, Password);
        await using RosBridgeServer bridge = await RosBridgeServer.StartAsync(new RosBridgeServerOptions { Port = 0, Certificate = certificate });
        await using RosSocket socket = new(new WebSocketNetProtocol(bridge.Uri) { RemoteCertificateValidationCallback = TrustTestCertificate });

        await Wait.ForAsync(socket.ConnectAsync(), "a wss connection");
        await socket.CaughtUpAsync();
    }

    public void Dispose() => folder.Dispose();

    private bool TrustTestCertificate(object sender, X509Certificate? certificate, X509Chain? chain, SslPolicyErrors errors) =>
        certificate is not null && string.Equals(certificate.GetCertHashString(), thumbprint, StringComparison.OrdinalIgnoreCase);
}
