package org.robograph.jipc.testutil;

import org.bouncycastle.asn1.x500.X500Name;
import org.bouncycastle.asn1.x509.BasicConstraints;
import org.bouncycastle.asn1.x509.Extension;
import org.bouncycastle.asn1.x509.GeneralName;
import org.bouncycastle.asn1.x509.GeneralNames;
import org.bouncycastle.cert.X509v3CertificateBuilder;
import org.bouncycastle.cert.jcajce.JcaX509CertificateConverter;
import org.bouncycastle.cert.jcajce.JcaX509v3CertificateBuilder;
import org.bouncycastle.openssl.jcajce.JcaPEMWriter;
import org.bouncycastle.openssl.jcajce.JcaPKCS8Generator;
import org.bouncycastle.operator.jcajce.JcaContentSignerBuilder;

import java.io.File;
import java.io.FileWriter;
import java.math.BigInteger;
import java.nio.file.Path;
import java.security.KeyPair;
import java.security.KeyPairGenerator;
import java.security.cert.X509Certificate;
import java.security.spec.ECGenParameterSpec;
import java.time.Instant;
import java.time.temporal.ChronoUnit;
import java.util.Date;

/** A throw-away CA with a server certificate for 127.0.0.1/localhost and client certificates, as PEM files. */
public final class TestCertificates {
    public final File caCert;
    public final File serverCert;
    public final File serverKey;
    public final File clientCert;
    public final File clientKey;
    public final File otherCaCert;

    private final KeyPair caKeys;
    private final X509Certificate ca;
    private long serial = 1;

    public TestCertificates(Path dir) throws Exception {
        caKeys = keys();
        ca = sign(new X500Name("CN=JIPC Test CA"), caKeys, new X500Name("CN=JIPC Test CA"), caKeys, true, null);
        caCert = write(dir.resolve("ca.pem"), ca);
        KeyPair server = keys();
        serverCert = write(dir.resolve("server.pem"), sign(new X500Name("CN=localhost"), server,
                new X500Name("CN=JIPC Test CA"), caKeys, false, new GeneralNames(new GeneralName[] {
                    new GeneralName(GeneralName.dNSName, "localhost"),
                    new GeneralName(GeneralName.iPAddress, "127.0.0.1")})));
        serverKey = writeKey(dir.resolve("server.key"), server);
        KeyPair client = keys();
        clientCert = write(dir.resolve("client.pem"), sign(new X500Name("CN=r1/nav"), client,
                new X500Name("CN=JIPC Test CA"), caKeys, false, null));
        clientKey = writeKey(dir.resolve("client.key"), client);
        KeyPair other = keys();
        otherCaCert = write(dir.resolve("other-ca.pem"), sign(new X500Name("CN=Other CA"), other,
                new X500Name("CN=Other CA"), other, true, null));
    }

    private static KeyPair keys() throws Exception {
        KeyPairGenerator g = KeyPairGenerator.getInstance("EC");
        g.initialize(new ECGenParameterSpec("secp256r1"));
        return g.generateKeyPair();
    }

    private X509Certificate sign(X500Name subject, KeyPair subjectKeys, X500Name issuer, KeyPair issuerKeys,
                                 boolean isCa, GeneralNames san) throws Exception {
        Instant now = Instant.now();
        X509v3CertificateBuilder b = new JcaX509v3CertificateBuilder(issuer, BigInteger.valueOf(serial++),
                Date.from(now.minus(1, ChronoUnit.HOURS)), Date.from(now.plus(1, ChronoUnit.DAYS)), subject,
                subjectKeys.getPublic());
        b.addExtension(Extension.basicConstraints, true, new BasicConstraints(isCa));
        if (san != null) {
            b.addExtension(Extension.subjectAlternativeName, false, san);
        }
        return new JcaX509CertificateConverter().getCertificate(
                b.build(new JcaContentSignerBuilder("SHA256withECDSA").build(issuerKeys.getPrivate())));
    }

    private static File write(Path p, Object pem) throws Exception {
        try (JcaPEMWriter w = new JcaPEMWriter(new FileWriter(p.toFile()))) {
            w.writeObject(pem);
        }
        return p.toFile();
    }

    private static File writeKey(Path p, KeyPair k) throws Exception {
        try (JcaPEMWriter w = new JcaPEMWriter(new FileWriter(p.toFile()))) {
            w.writeObject(new JcaPKCS8Generator(k.getPrivate(), null));
        }
        return p.toFile();
    }
}
