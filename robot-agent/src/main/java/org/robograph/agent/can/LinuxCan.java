package org.robograph.agent.can;

import com.sun.jna.Library;
import com.sun.jna.Memory;
import com.sun.jna.Native;
import com.sun.jna.NativeLong;
import com.sun.jna.Pointer;
import com.sun.jna.Structure;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.util.List;

/**
 * The one class that touches native code: libc calls on a {@code PF_CAN}/{@code SOCK_RAW}/
 * {@code CAN_RAW} socket, and the kernel structure layouts ({@code linux/can.h}). Failures become
 * {@link NativeCanException}s with errno and {@code strerror} text.
 */
final class LinuxCan {

    static final int PF_CAN = 29;
    static final int AF_CAN = PF_CAN;
    static final int SOCK_RAW = 3;
    static final int CAN_RAW = 1;
    static final int SOL_CAN_RAW = 101;
    static final int CAN_RAW_FILTER = 1;
    static final int SHUT_RDWR = 2;
    static final short POLLIN = 0x001;
    static final int CAN_MTU = 16;
    static final int SOCKADDR_CAN_SIZE = 24;
    static final int CAN_FILTER_SIZE = 8;

    private LinuxCan() {
    }

    /** The libc functions used, mapped by JNA; errno is read with {@link Native#getLastError()}. */
    interface LibC extends Library {
        int socket(int domain, int type, int protocol);

        int if_nametoindex(String name);

        int bind(int fd, SockaddrCan addr, int addrlen);

        NativeLong read(int fd, Pointer buf, NativeLong count);

        NativeLong write(int fd, Pointer buf, NativeLong count);

        int setsockopt(int fd, int level, int optname, Pointer optval, int optlen);

        int poll(Pointer fds, int nfds, int timeoutMillis);

        int shutdown(int fd, int how);

        int close(int fd);

        String strerror(int errnum);
    }

    private static final class Holder {
        static final LibC LIBC = Native.load("c", LibC.class);
    }

    static LibC libc() {
        return Holder.LIBC;
    }

    /** A kernel structure whose field offsets can be checked. */
    public abstract static class KernelStruct extends Structure {
        /** Offset of the named field as JNA lays it out with the platform's alignment rules. */
        public int offsetOf(String field) {
            return fieldOffset(field);
        }
    }

    /** {@code struct sockaddr_can}: family, interface index, 16-byte address union (tp / j1939). */
    @Structure.FieldOrder({"can_family", "can_ifindex", "rx_id", "tx_id", "j1939_rest"})
    public static final class SockaddrCan extends KernelStruct {
        public short can_family;
        public int can_ifindex;
        public int rx_id;
        public int tx_id;
        public byte[] j1939_rest = new byte[8];
    }

    /** {@code struct can_frame}: the 16 bytes read and written on a raw socket. */
    @Structure.FieldOrder({"can_id", "len", "__pad", "__res0", "len8_dlc", "data"})
    public static final class CanFrameStruct extends KernelStruct {
        public int can_id;
        public byte len;
        public byte __pad;
        public byte __res0;
        public byte len8_dlc;
        public byte[] data = new byte[8];
    }

    /** {@code struct can_filter}. */
    @Structure.FieldOrder({"can_id", "can_mask"})
    public static final class CanFilterStruct extends KernelStruct {
        public int can_id;
        public int can_mask;
    }

    /** {@code struct pollfd}. */
    @Structure.FieldOrder({"fd", "events", "revents"})
    public static final class PollFd extends KernelStruct {
        public int fd;
        public short events;
        public short revents;
    }

    /** The 16 bytes of {@code struct can_frame} for a frame, in native byte order. */
    static byte[] encode(CanFrame frame) {
        ByteBuffer b = ByteBuffer.allocate(CAN_MTU).order(ByteOrder.nativeOrder());
        b.putInt(frame.kernelId());
        b.put((byte) frame.length());
        b.put((byte) 0).put((byte) 0).put((byte) 0);
        b.put(frame.data());
        return b.array();
    }

    /** Reads {@code struct can_frame} bytes; error frames are refused with a clear message. */
    static CanFrame decode(byte[] bytes) {
        if (bytes.length != CAN_MTU) {
            throw new IllegalArgumentException("struct can_frame is 16 bytes, got " + bytes.length);
        }
        ByteBuffer b = ByteBuffer.wrap(bytes).order(ByteOrder.nativeOrder());
        int canId = b.getInt();
        int len = b.get() & 0xFF;
        byte[] data = new byte[8];
        b.position(8);
        b.get(data);
        return CanFrame.fromKernel(canId, len, data);
    }

    static NativeCanException error(String call, String message) {
        int errno = Native.getLastError();
        String text;
        try {
            text = libc().strerror(errno);
        } catch (RuntimeException | UnsatisfiedLinkError e) {
            text = "errno " + errno;
        }
        return new NativeCanException(call, errno, text, message);
    }

    /** Opens a raw CAN socket bound to {@code iface}; returns the file descriptor. */
    static int openRaw(String iface) throws NativeCanException {
        LibC c = libc();
        int fd = c.socket(PF_CAN, SOCK_RAW, CAN_RAW);
        if (fd < 0) {
            int errno = Native.getLastError();
            if (errno == NativeCanException.EAFNOSUPPORT) {
                throw error("socket", "SocketCAN is not available: this kernel has no CAN support "
                        + "(socket(PF_CAN, SOCK_RAW, CAN_RAW) failed with EAFNOSUPPORT). Load the modules "
                        + "(modprobe can_raw; for a virtual bus: modprobe vcan; ip link add dev vcan0 type vcan; "
                        + "ip link set up vcan0), or use the in-process bus instead: --can loopback "
                        + "(LoopbackCanBus.network().openNode(name)), or a bus over TCP: --can socketcand:HOST:PORT");
            }
            throw error("socket", "cannot create a CAN_RAW socket");
        }
        try {
            int index = c.if_nametoindex(iface);
            if (index == 0) {
                throw error("if_nametoindex", "no network interface '" + iface
                        + "' (list them with: ip link show type can; ip link show type vcan)");
            }
            SockaddrCan addr = new SockaddrCan();
            addr.can_family = (short) AF_CAN;
            addr.can_ifindex = index;
            addr.write();
            if (c.bind(fd, addr, addr.size()) < 0) {
                throw error("bind", "cannot bind a CAN_RAW socket to '" + iface + "'");
            }
            return fd;
        } catch (NativeCanException e) {
            c.close(fd);
            throw e;
        }
    }

    static void setFilters(int fd, List<CanFilter> filters) throws NativeCanException {
        Memory mem = null;
        if (!filters.isEmpty()) {
            mem = new Memory((long) CAN_FILTER_SIZE * filters.size());
            for (int i = 0; i < filters.size(); i++) {
                mem.setInt(8L * i, filters.get(i).id());
                mem.setInt(8L * i + 4, filters.get(i).mask());
            }
        }
        if (libc().setsockopt(fd, SOL_CAN_RAW, CAN_RAW_FILTER, mem, CAN_FILTER_SIZE * filters.size()) < 0) {
            throw error("setsockopt", "cannot set CAN_RAW_FILTER");
        }
    }

    static void write(int fd, CanFrame frame) throws NativeCanException {
        Memory mem = new Memory(CAN_MTU);
        mem.write(0, encode(frame), 0, CAN_MTU);
        long n = libc().write(fd, mem, new NativeLong(CAN_MTU)).longValue();
        if (n != CAN_MTU) {
            throw n < 0 ? error("write", "cannot send " + frame) : new NativeCanException("write", 0, "short write",
                    "wrote " + n + " of 16 bytes of " + frame);
        }
    }

    /** Waits up to {@code timeoutMillis} for a readable socket; true when a frame can be read. */
    static boolean pollIn(int fd, Memory pollfd, int timeoutMillis) throws NativeCanException {
        pollfd.setInt(0, fd);
        pollfd.setShort(4, POLLIN);
        pollfd.setShort(6, (short) 0);
        int r = libc().poll(pollfd, 1, timeoutMillis);
        if (r < 0) {
            if (Native.getLastError() == 4) { // EINTR
                return false;
            }
            throw error("poll", "cannot wait for CAN frames");
        }
        return r > 0 && (pollfd.getShort(6) & POLLIN) != 0;
    }

    /** Reads one frame; empty for an error frame (which a filter normally keeps away). */
    static java.util.Optional<CanFrame> read(int fd, Memory buf) throws NativeCanException {
        long n = libc().read(fd, buf, new NativeLong(CAN_MTU)).longValue();
        if (n < 0) {
            throw error("read", "cannot read a CAN frame");
        }
        if (n == 0) {
            return java.util.Optional.empty();
        }
        if (n != CAN_MTU) {
            throw new NativeCanException("read", 0, "short read", "read " + n + " bytes, expected a 16-byte struct can_frame");
        }
        byte[] bytes = buf.getByteArray(0, CAN_MTU);
        if ((ByteBuffer.wrap(bytes).order(ByteOrder.nativeOrder()).getInt(0) & CanFrame.ERR_FLAG) != 0) {
            return java.util.Optional.empty();
        }
        return java.util.Optional.of(decode(bytes));
    }

    static void shutdown(int fd) {
        libc().shutdown(fd, SHUT_RDWR);
    }

    static void close(int fd) {
        libc().close(fd);
    }
}
