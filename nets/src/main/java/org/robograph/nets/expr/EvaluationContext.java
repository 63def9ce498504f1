package org.robograph.nets.expr;

import java.util.Map;
import java.util.Optional;

/**
 * The names an expression sees (NET-FORMAT.md "Expressions"). The dispatcher implements it per instance
 * and event; {@link SimpleEvaluationContext} serves tests and tools.
 */
public interface EvaluationContext {
    Map<String, Object> params();

    Map<String, Object> vars();

    /** Read-only dispatcher settings, e.g. {@code globals.robot}. */
    Map<String, Object> globals();

    /** Payload of the triggering message; empty for immediate transitions and place actions. */
    Optional<Object> msg();

    /** Sender of the triggering message. */
    Optional<String> sender();

    /** Seconds on the dispatcher clock. */
    double now();

    /** Latest payload of {@code type} seen by this instance, from senders matching {@code fromPattern} (null = scope). */
    Optional<Object> last(String type, String fromPattern);

    boolean timerRunning(String name);

    /** Seconds since the timer was (re)started; 0 when it is not running. */
    double timerElapsed(String name);

    /** Seconds until the timer expires; 0 when it is not running. */
    double timerRemaining(String name);

    /** Extra functions a host adds (e.g. the fleet coordinator's helpers), callable as {@code name(args)}. */
    default Optional<Object> hostFunctions() {
        return Optional.empty();
    }
}
