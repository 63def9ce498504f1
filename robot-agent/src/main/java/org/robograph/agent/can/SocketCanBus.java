package org.robograph.agent.can;

import com.sun.jna.Memory;
import java.time.Duration;
import java.util.List;
import java.util.Objects;
import java.util.Optional;
import java.util.function.Consumer;
import org.robograph.agent.can.internal.ReceiveQueue;

/**
 * A Linux SocketCAN raw socket ({@code PF_CAN}, {@code SOCK_RAW}, {@code CAN_RAW}) bound to one
 * interface such as {@code can0} or {@code vcan0}. Filters are installed in the kernel
 * ({@code CAN_RAW_FILTER}). A reader thread polls the socket with a short timeout so that
 * {@link #close()} never blocks on a quiet bus.
 */
public final class SocketCanBus implements CanBus {
    private static final int POLL_MILLIS = 100;

    private final String iface;
    private final int fd;
    private final ReceiveQueue receiver = new ReceiveQueue(4096);
    private final Thread reader;
    private volatile boolean closed;
    private volatile CanBusException readError;

    private SocketCanBus(String iface, int fd) {
        this.iface = iface;
        this.fd = fd;
        this.reader = new Thread(this::readLoop, "socketcan-" + iface);
        reader.setDaemon(true);
        reader.start();
    }

    /**
     * Opens a raw CAN socket on {@code iface}.
     *
     * @throws NativeCanException with {@code errno} 97 (EAFNOSUPPORT) and advice to use the loopback
     *     bus when the kernel has no CAN support, 19 (ENODEV) when the interface does not exist
     */
    public static SocketCanBus open(String iface) throws NativeCanException {
        Objects.requireNonNull(iface, "iface");
        return new SocketCanBus(iface, LinuxCan.openRaw(iface));
    }

    @Override
    public String name() {
        return iface;
    }

    @Override
    public void send(CanFrame frame) throws CanBusException {
        if (closed) {
            throw new CanBusException("SocketCAN bus '" + iface + "' is closed");
        }
        LinuxCan.write(fd, frame);
    }

    @Override
    public Registration onReceive(Consumer<CanFrame> listener) {
        return receiver.addListener(Objects.requireNonNull(listener, "listener"));
    }

    @Override
    public Optional<CanFrame> receive(Duration timeout) throws CanBusException {
        if (readError != null) {
            throw new CanBusException("reading from '" + iface + "' failed", readError);
        }
        return receiver.take(timeout);
    }

    @Override
    public void setFilters(List<CanFilter> filters) throws CanBusException {
        if (closed) {
            throw new CanBusException("SocketCAN bus '" + iface + "' is closed");
        }
        LinuxCan.setFilters(fd, filters);
    }

    @Override
    public void close() {
        if (closed) {
            return;
        }
        closed = true;
        LinuxCan.shutdown(fd);
        receiver.close();
        if (Thread.currentThread() != reader) {
            try {
                reader.join(2L * POLL_MILLIS + 100);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
        }
        LinuxCan.close(fd);
    }

    private void readLoop() {
        Memory pollfd = new Memory(8);
        Memory buf = new Memory(LinuxCan.CAN_MTU);
        try {
            while (!closed) {
                if (LinuxCan.pollIn(fd, pollfd, POLL_MILLIS) && !closed) {
                    LinuxCan.read(fd, buf).ifPresent(receiver::deliver);
                }
            }
        } catch (NativeCanException e) {
            if (!closed) {
                readError = e;
                receiver.close();
            }
        }
    }

    @Override
    public String toString() {
        return "socketcan:" + iface;
    }
}
