package org.robograph.agent.can;

import java.io.IOException;

/** A CAN bus could not be opened, written or read. */
public class CanBusException extends IOException {
    public CanBusException(String message) {
        super(message);
    }

    public CanBusException(String message, Throwable cause) {
        super(message, cause);
    }
}
