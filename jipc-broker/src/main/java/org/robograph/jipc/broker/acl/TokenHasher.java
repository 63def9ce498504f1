package org.robograph.jipc.broker.acl;

import javax.crypto.SecretKeyFactory;
import javax.crypto.spec.PBEKeySpec;
import java.nio.charset.StandardCharsets;
import java.security.GeneralSecurityException;
import java.security.MessageDigest;
import java.security.SecureRandom;
import java.util.Base64;

/**
 * Salted token hashes: {@code pbkdf2-sha256$ITERATIONS$SALT$HASH} (salt and hash in Base64). Tokens are
 * never stored in clear; verification compares in constant time.
 */
public final class TokenHasher {
    /** The scheme prefix of every hash this class makes. */
    public static final String SCHEME = "pbkdf2-sha256";
    /** Default work factor: a few milliseconds per check. */
    public static final int DEFAULT_ITERATIONS = 20_000;

    private static final SecureRandom RANDOM = new SecureRandom();
    private static final String DUMMY = hash("dummy-token-for-timing", 16);

    private TokenHasher() {
    }

    /** Hashes a token with a fresh 16-byte salt and the default iterations. */
    public static String hash(String token) {
        return hash(token, DEFAULT_ITERATIONS);
    }

    /** Hashes a token with a fresh salt and the given iterations. */
    public static String hash(String token, int iterations) {
        byte[] salt = new byte[16];
        RANDOM.nextBytes(salt);
        byte[] h = pbkdf2(token, salt, iterations);
        Base64.Encoder b64 = Base64.getEncoder().withoutPadding();
        return SCHEME + "$" + iterations + "$" + b64.encodeToString(salt) + "$" + b64.encodeToString(h);
    }

    /** True when {@code token} matches {@code hash}; malformed hashes never match. */
    public static boolean verify(String token, String hash) {
        String[] parts = hash.split("\\$");
        if (parts.length != 4 || !SCHEME.equals(parts[0])) {
            return false;
        }
        try {
            int iterations = Integer.parseInt(parts[1]);
            if (iterations < 1 || iterations > 10_000_000) {
                return false;
            }
            byte[] salt = Base64.getDecoder().decode(parts[2]);
            byte[] expected = Base64.getDecoder().decode(parts[3]);
            return MessageDigest.isEqual(pbkdf2(token, salt, iterations), expected);
        } catch (IllegalArgumentException e) {
            return false;
        }
    }

    /** Burns the time of one verification, so that an unknown name cannot be told from a wrong token. */
    static void verifyDummy(String token) {
        verify(token, DUMMY);
    }

    /** Checks that a stored hash is well formed (used when loading the ACL file). */
    public static boolean isWellFormed(String hash) {
        String[] parts = hash.split("\\$");
        if (parts.length != 4 || !SCHEME.equals(parts[0])) {
            return false;
        }
        try {
            Integer.parseInt(parts[1]);
            Base64.getDecoder().decode(parts[2]);
            Base64.getDecoder().decode(parts[3]);
            return true;
        } catch (IllegalArgumentException e) {
            return false;
        }
    }

    private static byte[] pbkdf2(String token, byte[] salt, int iterations) {
        try {
            PBEKeySpec spec = new PBEKeySpec(token.toCharArray(), salt, iterations, 256);
            return SecretKeyFactory.getInstance("PBKDF2WithHmacSHA256").generateSecret(spec).getEncoded();
        } catch (GeneralSecurityException e) {
            throw new IllegalStateException("PBKDF2WithHmacSHA256 unavailable", e);
        }
    }

    static byte[] utf8(String s) {
        return s.getBytes(StandardCharsets.UTF_8);
    }
}
