package org.robograph.agent.can.socketcand;

import org.robograph.agent.can.CanBusException;

/** A socketcand element was malformed or unexpected; carries the offending element. */
public class SocketcandProtocolException extends CanBusException {
    private final String element;

    public SocketcandProtocolException(String element, String problem) {
        super(problem + ": '" + element + "'");
        this.element = element;
    }

    /** The element as received, e.g. {@code < send 12G 1 00 >}. */
    public String element() {
        return element;
    }
}
