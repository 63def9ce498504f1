package org.robograph.jipc.protocol;

/** The {@code code} values of {@code error} frames, as sent on the wire. */
public final class ErrorCode {
    /** Not valid JSON, not UTF-8, not an object, or nested too deeply. */
    public static final String BAD_FRAME = "bad_frame";
    /** Length prefix above the broker's limit; the connection is closed. */
    public static final String FRAME_TOO_LARGE = "frame_too_large";
    public static final String UNKNOWN_OP = "unknown_op";
    public static final String MISSING_FIELD = "missing_field";
    /** A field has the wrong JSON type or an invalid value (a malformed name or pattern). */
    public static final String INVALID_FIELD = "invalid_field";
    /** The first frame was not {@code hello}, or a second {@code hello} was sent. */
    public static final String HELLO_REQUIRED = "hello_required";
    public static final String UNSUPPORTED_VERSION = "unsupported_version";
    public static final String UNAUTHORIZED = "unauthorized";
    public static final String NAME_IN_USE = "name_in_use";
    public static final String FORBIDDEN = "forbidden";
    public static final String INVALID_DATA = "invalid_data";
    public static final String INVALID_SCHEMA = "invalid_schema";
    public static final String NO_RECEIVER = "no_receiver";
    public static final String UNKNOWN_QUERY = "unknown_query";
    public static final String SLOW_CONSUMER = "slow_consumer";
    public static final String TOO_MANY_SUBSCRIPTIONS = "too_many_subscriptions";
    public static final String TOO_MANY_ERRORS = "too_many_errors";
    public static final String IDLE_TIMEOUT = "idle_timeout";
    public static final String SHUTDOWN = "shutdown";

    private ErrorCode() {
    }
}
