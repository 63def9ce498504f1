package org.robograph.nets.archfixture;

import io.netty.buffer.ByteBuf;

/** A deliberate layering violation (test sources only, so the real import skips it) proving the nets rule bites. */
public final class NetsClassImportingNetty {
    public int size(ByteBuf buffer) {
        return buffer.readableBytes();
    }
}
