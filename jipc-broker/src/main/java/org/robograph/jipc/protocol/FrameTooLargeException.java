package org.robograph.jipc.protocol;

import io.netty.handler.codec.DecoderException;

/** A length prefix above the limit: the peer is answered {@code frame_too_large} and closed. */
public final class FrameTooLargeException extends DecoderException {
    private final long length;
    private final int max;

    public FrameTooLargeException(long length, int max) {
        super("frame of " + length + " bytes exceeds the limit of " + max + " bytes");
        this.length = length;
        this.max = max;
    }

    public long length() {
        return length;
    }

    public int max() {
        return max;
    }
}
