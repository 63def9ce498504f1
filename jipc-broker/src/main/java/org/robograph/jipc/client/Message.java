package org.robograph.jipc.client;

import com.fasterxml.jackson.core.type.TypeReference;
import org.robograph.jipc.protocol.Id;
import org.robograph.jipc.protocol.Json;
import org.robograph.jipc.protocol.RawJson;
import org.robograph.jipc.protocol.ServerFrame;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.util.Collections;
import java.util.Map;
import java.util.Optional;

/** A received message. {@link #data()} is decoded from JSON on first use. */
public final class Message {
    private static final TypeReference<Map<String, Object>> MAP = new TypeReference<>() { };

    private final ServerFrame.Msg frame;
    private volatile Map<String, Object> data;

    Message(ServerFrame.Msg frame) {
        this.frame = frame;
    }

    public String type() {
        return frame.type();
    }

    /** The sender, as stamped by the broker. */
    public String from() {
        return frame.from();
    }

    /** The receiver name or pattern the sender addressed, if any. */
    public Optional<String> to() {
        return frame.to();
    }

    /** Broker time of publication, ms since the epoch. */
    public long timestamp() {
        return frame.ts();
    }

    /** The broker's sequence number. */
    public long seq() {
        return frame.seq();
    }

    public Optional<String> mid() {
        return frame.mid().map(Id::text);
    }

    /** Present when this is a query awaiting a {@link JipcClient#reply reply}. */
    public Optional<String> qid() {
        return frame.qid().map(Id::text);
    }

    public boolean isQuery() {
        return frame.qid().isPresent();
    }

    /** The data as an unmodifiable map (Jackson types: String, Number, Boolean, List, Map). */
    public Map<String, Object> data() {
        Map<String, Object> d = data;
        if (d == null) {
            try {
                d = Collections.unmodifiableMap(Json.MAPPER.readValue(frame.data().bytes(), MAP));
            } catch (IOException e) {
                throw new UncheckedIOException("message data is not a JSON object", e);
            }
            data = d;
        }
        return d;
    }

    /** The data exactly as received, JSON text. */
    public String rawData() {
        return frame.data().toString();
    }

    RawJson raw() {
        return frame.data();
    }

    ServerFrame.Msg frame() {
        return frame;
    }

    @Override
    public String toString() {
        return "Message[" + type() + " from " + from() + to().map(t -> " to " + t).orElse("") + " " + rawData() + "]";
    }
}
