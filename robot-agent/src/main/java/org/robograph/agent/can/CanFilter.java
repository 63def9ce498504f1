package org.robograph.agent.can;

/**
 * An acceptance filter with the semantics of the kernel's {@code struct can_filter}: a received
 * frame matches when {@code (frame.kernelId() & mask) == (id & mask)}, where both words may carry
 * the EFF and RTR flag bits. Setting {@link CanFrame#EFF_FLAG} in the mask makes the filter
 * match only the frame format given by the EFF bit of {@code id}; likewise for RTR. Setting
 * {@link #INVERT} in {@code id} inverts the match ({@code CAN_INV_FILTER}).
 *
 * @param id identifier and flag bits to compare against
 * @param mask which bits of the identifier word take part
 */
public record CanFilter(int id, int mask) {

    /** {@code CAN_INV_FILTER}: the filter matches frames that do not match it. */
    public static final int INVERT = 0x2000_0000;

    /** Matches every frame. */
    public static final CanFilter ALL = new CanFilter(0, 0);

    /** Exactly one 11-bit identifier, data or remote. */
    public static CanFilter standard(int id) {
        return new CanFilter(id, CanFrame.EFF_FLAG | CanFrame.MAX_STANDARD_ID);
    }

    /** 11-bit frames whose identifier equals {@code id} in the bits set in {@code mask}. */
    public static CanFilter standard(int id, int mask) {
        return new CanFilter(id, CanFrame.EFF_FLAG | (mask & CanFrame.MAX_STANDARD_ID));
    }

    /** 29-bit frames whose identifier equals {@code id} in the bits set in {@code mask}. */
    public static CanFilter extended(int id, int mask) {
        return new CanFilter(CanFrame.EFF_FLAG | id, CanFrame.EFF_FLAG | (mask & CanFrame.MAX_EXTENDED_ID));
    }

    /** This filter with its match inverted. */
    public CanFilter inverted() {
        return new CanFilter(id ^ INVERT, mask);
    }

    public boolean matches(CanFrame frame) {
        boolean match = (frame.kernelId() & mask) == (id & mask & ~INVERT);
        return (id & INVERT) != 0 ? !match : match;
    }
}
