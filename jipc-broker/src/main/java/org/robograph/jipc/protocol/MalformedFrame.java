package org.robograph.jipc.protocol;

/** What {@link OpDecoder} passes on for a frame body that could not be parsed. */
public record MalformedFrame(ProtocolException problem) {
}
