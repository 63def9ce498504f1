package org.robograph.agent.can;

/** A libc call on a SocketCAN socket failed; carries the call, {@code errno} and its text. */
public class NativeCanException extends CanBusException {
    /** errno: address family not supported (the kernel has no CAN support). */
    public static final int EAFNOSUPPORT = 97;
    /** errno: no such device (unknown interface). */
    public static final int ENODEV = 19;

    private final String call;
    private final int errno;
    private final String errorText;

    public NativeCanException(String call, int errno, String errorText, String message) {
        super(message + " [" + call + ": errno " + errno + ", " + errorText + "]");
        this.call = call;
        this.errno = errno;
        this.errorText = errorText;
    }

    /** The libc function that failed, e.g. {@code socket}. */
    public String call() {
        return call;
    }

    public int errno() {
        return errno;
    }

    /** {@code strerror(errno)}. */
    public String errorText() {
        return errorText;
    }
}
