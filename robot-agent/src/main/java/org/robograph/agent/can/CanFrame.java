package org.robograph.agent.can;

import java.util.Arrays;
import java.util.HexFormat;

/**
 * A classic CAN 2.0 frame: an 11-bit (standard) or 29-bit (extended) identifier, a remote
 * transmission request flag and 0 to 8 data bytes. Close to the kernel's {@code struct can_frame}:
 * {@link #kernelId()} gives the {@code can_id} word with its EFF/RTR flag bits.
 *
 * <p>A remote frame carries a data length code but no data; {@link #length()} is that code.
 *
 * @param id the identifier without flag bits
 * @param extended true for a 29-bit identifier
 * @param remote true for a remote transmission request
 * @param length the data length code, 0..8 (equals {@code data.length} for a data frame)
 * @param data the payload, empty for a remote frame; copied in and out
 */
public record CanFrame(int id, boolean extended, boolean remote, int length, byte[] data) {

    public static final int MAX_STANDARD_ID = 0x7FF;
    public static final int MAX_EXTENDED_ID = 0x1FFF_FFFF;
    public static final int MAX_DATA_LENGTH = 8;

    /** Kernel flag: the identifier is 29 bits. */
    public static final int EFF_FLAG = 0x8000_0000;
    /** Kernel flag: remote transmission request. */
    public static final int RTR_FLAG = 0x4000_0000;
    /** Kernel flag: error message frame. */
    public static final int ERR_FLAG = 0x2000_0000;

    public CanFrame {
        int max = extended ? MAX_EXTENDED_ID : MAX_STANDARD_ID;
        if (id < 0 || id > max) {
            throw new IllegalArgumentException(String.format(
                    "CAN id 0x%X out of range for a %s frame (0x0..0x%X)",
                    id, extended ? "29-bit extended" : "11-bit standard", max));
        }
        if (data == null) {
            throw new IllegalArgumentException("CAN data must not be null (use an empty array)");
        }
        if (data.length > MAX_DATA_LENGTH) {
            throw new IllegalArgumentException(
                    "CAN data of " + data.length + " bytes exceeds the classic CAN maximum of 8");
        }
        if (length < 0 || length > MAX_DATA_LENGTH) {
            throw new IllegalArgumentException("CAN data length " + length + " out of range 0..8");
        }
        if (remote && data.length != 0) {
            throw new IllegalArgumentException("a remote (RTR) frame carries no data, got " + data.length + " bytes");
        }
        if (!remote && data.length != length) {
            throw new IllegalArgumentException(
                    "CAN data length " + length + " does not match " + data.length + " data bytes");
        }
        data = data.clone();
    }

    /** A data frame with an 11-bit identifier. */
    public static CanFrame standard(int id, byte... data) {
        return new CanFrame(id, false, false, checkedLength(data), data);
    }

    /** A data frame with a 29-bit identifier. */
    public static CanFrame extended(int id, byte... data) {
        return new CanFrame(id, true, false, checkedLength(data), data);
    }

    /** A remote transmission request asking for {@code length} bytes. */
    public static CanFrame remote(int id, boolean extended, int length) {
        return new CanFrame(id, extended, true, length, new byte[0]);
    }

    /** Builds a frame from the kernel's {@code can_id} word (with flags), length and data bytes. */
    public static CanFrame fromKernel(int canId, int length, byte[] data) {
        if ((canId & ERR_FLAG) != 0) {
            throw new IllegalArgumentException(String.format("CAN error frame 0x%08X is not a data or remote frame", canId));
        }
        boolean ext = (canId & EFF_FLAG) != 0;
        boolean rtr = (canId & RTR_FLAG) != 0;
        int id = canId & (ext ? MAX_EXTENDED_ID : MAX_STANDARD_ID);
        if (length > MAX_DATA_LENGTH) {
            throw new IllegalArgumentException("CAN data length " + length + " out of range 0..8");
        }
        return new CanFrame(id, ext, rtr, length, rtr ? new byte[0] : Arrays.copyOf(data, length));
    }

    private static int checkedLength(byte[] data) {
        if (data == null) {
            throw new IllegalArgumentException("CAN data must not be null (use an empty array)");
        }
        return data.length;
    }

    /** The kernel's {@code can_id}: identifier plus EFF and RTR flags. */
    public int kernelId() {
        return id | (extended ? EFF_FLAG : 0) | (remote ? RTR_FLAG : 0);
    }

    @Override
    public byte[] data() {
        return data.clone();
    }

    /** Data byte {@code i} as an unsigned value. */
    public int dataByte(int i) {
        return data[i] & 0xFF;
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof CanFrame f && f.id == id && f.extended == extended && f.remote == remote
                && f.length == length && Arrays.equals(f.data, data);
    }

    @Override
    public int hashCode() {
        return (31 * Integer.hashCode(kernelId()) + length) * 31 + Arrays.hashCode(data);
    }

    /** candump style: {@code 123#DEADBEEF}, {@code 1ABCDEF0#01}, {@code 123#R4}. */
    @Override
    public String toString() {
        String ident = extended ? String.format("%08X", id) : String.format("%03X", id);
        return ident + "#" + (remote ? "R" + length : HexFormat.of().withUpperCase().formatHex(data));
    }
}
