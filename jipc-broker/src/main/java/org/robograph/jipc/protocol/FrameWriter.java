package org.robograph.jipc.protocol;

import com.fasterxml.jackson.core.JsonGenerator;
import io.netty.buffer.ByteBuf;
import io.netty.buffer.ByteBufOutputStream;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.util.Optional;

/**
 * Writes frames in wire form: the 4-byte length prefix, then the JSON object. The frequent frames
 * ({@code msg}, {@code pub}, {@code ack}, {@code reply}) are written by hand, the rest with Jackson.
 */
public final class FrameWriter {
    private static final byte[] MSG_TYPE = Json.ascii("{\"op\":\"msg\",\"type\":");
    private static final byte[] FROM = Json.ascii(",\"from\":");
    private static final byte[] TO = Json.ascii(",\"to\":");
    private static final byte[] TS = Json.ascii(",\"ts\":");
    private static final byte[] SEQ = Json.ascii(",\"seq\":");
    private static final byte[] DATA = Json.ascii(",\"data\":");
    private static final byte[] MID = Json.ascii(",\"mid\":");
    private static final byte[] QID = Json.ascii(",\"qid\":");
    private static final byte[] ACK_TRUE = Json.ascii(",\"ack\":true");
    private static final byte[] PUB_TYPE = Json.ascii("{\"op\":\"pub\",\"type\":");
    private static final byte[] QUERY_TYPE = Json.ascii("{\"op\":\"query\",\"type\":");
    private static final byte[] ACK_MID = Json.ascii("{\"op\":\"ack\",\"mid\":");
    private static final byte[] DELIVERED = Json.ascii(",\"delivered\":");
    private static final byte[] REPLY_QID = Json.ascii("{\"op\":\"reply\",\"qid\":");

    private FrameWriter() {
    }

    /** Appends {@code frame} with its length prefix to {@code out}. */
    public static void write(Frame frame, ByteBuf out) {
        int start = out.writerIndex();
        out.writeInt(0);
        writeBody(frame, out);
        out.setInt(start, out.writerIndex() - start - 4);
    }

    /** Appends only the JSON object (for transports with their own framing, e.g. WebSocket). */
    public static void writeBody(Frame frame, ByteBuf out) {
        if (frame instanceof ServerFrame.Msg m) {
            msg(m.type(), m.from(), m.to().orElse(null), m.ts(), m.seq(), m.data(), m.mid().orElse(null),
                    m.qid().orElse(null), out);
        } else if (frame instanceof ClientFrame.Pub p) {
            out.writeBytes(PUB_TYPE);
            Json.writeString(out, p.type());
            if (p.to().isPresent()) {
                out.writeBytes(TO);
                Json.writeString(out, p.to().get().toString());
            }
            if (p.mid().isPresent()) {
                out.writeBytes(MID);
                Json.writeId(out, p.mid().get());
            }
            if (p.ack()) {
                out.writeBytes(ACK_TRUE);
            }
            out.writeBytes(DATA);
            out.writeBytes(p.data().bytes());
            out.writeByte('}');
        } else if (frame instanceof ClientFrame.Query q) {
            out.writeBytes(QUERY_TYPE);
            Json.writeString(out, q.type());
            if (q.to().isPresent()) {
                out.writeBytes(TO);
                Json.writeString(out, q.to().get().toString());
            }
            out.writeBytes(QID);
            Json.writeId(out, q.qid());
            out.writeBytes(DATA);
            out.writeBytes(q.data().bytes());
            out.writeByte('}');
        } else if (frame instanceof ServerFrame.Ack a) {
            out.writeBytes(ACK_MID);
            Json.writeId(out, a.mid());
            out.writeBytes(DELIVERED);
            Json.writeLong(out, a.delivered());
            out.writeByte('}');
        } else if (frame instanceof ServerFrame.Reply r) {
            out.writeBytes(REPLY_QID);
            Json.writeId(out, r.qid());
            out.writeBytes(FROM);
            Json.writeString(out, r.from());
            out.writeBytes(DATA);
            out.writeBytes(r.data().bytes());
            out.writeByte('}');
        } else if (frame instanceof ClientFrame.Reply r) {
            out.writeBytes(REPLY_QID);
            Json.writeId(out, r.qid());
            out.writeBytes(TO);
            Json.writeString(out, r.to());
            out.writeBytes(DATA);
            out.writeBytes(r.data().bytes());
            out.writeByte('}');
        } else {
            withJackson(frame, out);
        }
    }

    /** Appends a {@code msg} frame (prefix included) without building a record first. */
    public static void writeMsg(String type, String from, String to, long ts, long seq, RawJson data, Id mid, Id qid,
                                ByteBuf out) {
        int start = out.writerIndex();
        out.writeInt(0);
        msg(type, from, to, ts, seq, data, mid, qid, out);
        out.setInt(start, out.writerIndex() - start - 4);
    }

    private static void msg(String type, String from, String to, long ts, long seq, RawJson data, Id mid, Id qid,
                            ByteBuf out) {
        out.writeBytes(MSG_TYPE);
        Json.writeString(out, type);
        out.writeBytes(FROM);
        Json.writeString(out, from);
        if (to != null) {
            out.writeBytes(TO);
            Json.writeString(out, to);
        }
        out.writeBytes(TS);
        Json.writeLong(out, ts);
        out.writeBytes(SEQ);
        Json.writeLong(out, seq);
        if (mid != null) {
            out.writeBytes(MID);
            Json.writeId(out, mid);
        }
        if (qid != null) {
            out.writeBytes(QID);
            Json.writeId(out, qid);
        }
        out.writeBytes(DATA);
        out.writeBytes(data.bytes());
        out.writeByte('}');
    }

    private static void withJackson(Frame frame, ByteBuf out) {
        try (JsonGenerator g = Json.FACTORY.createGenerator((java.io.OutputStream) new ByteBufOutputStream(out))) {
            g.writeStartObject();
            g.writeStringField("op", frame.op());
            if (frame instanceof ClientFrame.Hello h) {
                g.writeNumberField("v", h.version());
                g.writeStringField("name", h.name());
                if (h.token().isPresent()) {
                    g.writeStringField("token", h.token().get());
                }
            } else if (frame instanceof ClientFrame.Define d) {
                g.writeStringField("type", d.type());
                if (d.schemaJson().isPresent()) {
                    g.writeFieldName("schema");
                    raw(g, d.schemaJson().get());
                }
                g.writeBooleanField("latest", d.latest());
                g.writeStringField("doc", d.doc());
            } else if (frame instanceof ClientFrame.Sub s) {
                g.writeStringField("sid", s.sid());
                g.writeStringField("type", s.type().toString());
                if (s.from().isPresent()) {
                    g.writeStringField("from", s.from().get().toString());
                }
                if (s.self()) {
                    g.writeBooleanField("self", true);
                }
            } else if (frame instanceof ClientFrame.Unsub u) {
                g.writeStringField("sid", u.sid());
            } else if (frame instanceof ClientFrame.Catalog c) {
                id(g, "qid", c.qid());
            } else if (frame instanceof ClientFrame.Ping p) {
                g.writeFieldName("t");
                raw(g, p.t());
            } else if (frame instanceof ServerFrame.Welcome w) {
                g.writeNumberField("v", w.version());
                g.writeStringField("name", w.name());
                g.writeStringField("session", w.session());
                g.writeStringField("server", w.server());
                g.writeNumberField("maxFrame", w.maxFrame());
                g.writeNumberField("idleTimeoutMs", w.idleTimeoutMs());
                if (!w.user().isEmpty()) {
                    g.writeStringField("user", w.user());
                    g.writeArrayFieldStart("roles");
                    for (String r : w.roles()) {
                        g.writeString(r);
                    }
                    g.writeEndArray();
                }
            } else if (frame instanceof ServerFrame.Catalog c) {
                id(g, "qid", c.qid());
                g.writeArrayFieldStart("types");
                for (ServerFrame.CatalogEntry e : c.types()) {
                    g.writeStartObject();
                    g.writeStringField("type", e.type());
                    g.writeFieldName("schema");
                    if (e.schema().isPresent()) {
                        raw(g, e.schema().get());
                    } else {
                        g.writeNull();
                    }
                    g.writeBooleanField("latest", e.latest());
                    g.writeStringField("doc", e.doc());
                    g.writeArrayFieldStart("publishers");
                    for (String s : e.publishers()) {
                        g.writeString(s);
                    }
                    g.writeEndArray();
                    g.writeArrayFieldStart("subscribers");
                    for (String s : e.subscribers()) {
                        g.writeString(s);
                    }
                    g.writeEndArray();
                    g.writeEndObject();
                }
                g.writeEndArray();
            } else if (frame instanceof ServerFrame.Error e) {
                g.writeStringField("code", e.code());
                g.writeStringField("message", e.message());
                Optional<String> ref = e.ref();
                if (ref.isPresent()) {
                    g.writeStringField("ref", ref.get());
                }
            } else if (frame instanceof ServerFrame.Pong p) {
                g.writeFieldName("t");
                raw(g, p.t());
            } else {
                throw new IllegalStateException("no writer for " + frame.op());
            }
            g.writeEndObject();
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    private static void id(JsonGenerator g, String field, Id id) throws IOException {
        if (id.numeric()) {
            g.writeFieldName(field);
            g.writeNumber(id.text());
        } else {
            g.writeStringField(field, id.text());
        }
    }

    private static void raw(JsonGenerator g, RawJson raw) throws IOException {
        g.writeRawValue(new String(raw.bytes(), StandardCharsets.UTF_8));
    }
}
