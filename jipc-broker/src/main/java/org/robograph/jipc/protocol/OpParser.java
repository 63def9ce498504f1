package org.robograph.jipc.protocol;

import com.fasterxml.jackson.core.JsonParser;
import com.fasterxml.jackson.core.JsonToken;
import com.fasterxml.jackson.core.exc.StreamConstraintsException;
import com.fasterxml.jackson.core.io.JsonStringEncoder;
import com.fasterxml.jackson.databind.JsonNode;
import io.netty.buffer.ByteBuf;
import io.netty.buffer.ByteBufUtil;
import io.netty.util.CharsetUtil;

import java.io.IOException;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Optional;

/**
 * Parses one frame body (UTF-8 JSON, one object) into a {@link Frame}, with Jackson's streaming parser.
 * {@code data}, {@code schema} and {@code t} are kept as raw JSON and not decoded. Every problem is a
 * {@link ProtocolException} naming it. Thread-safe; one instance per direction.
 */
public final class OpParser {
    /** What the broker reads: client frames. */
    public static final OpParser CLIENT_FRAMES = new OpParser(true);
    /** What a client reads: server frames. */
    public static final OpParser SERVER_FRAMES = new OpParser(false);

    private static final ThreadLocal<byte[]> SCRATCH = ThreadLocal.withInitial(() -> new byte[4096]);

    private final boolean clientFrames;

    private OpParser(boolean clientFrames) {
        this.clientFrames = clientFrames;
    }

    /** Parses a frame body held in {@code body} (not released). */
    public Frame parse(ByteBuf body) throws ProtocolException {
        return parse(body, body.readerIndex(), body.readableBytes());
    }

    /** Parses the {@code len} bytes at {@code index} of {@code buf} (indexes not changed). */
    public Frame parse(ByteBuf buf, int index, int len) throws ProtocolException {
        if (len == 0) {
            throw new ProtocolException(ErrorCode.BAD_FRAME, "empty frame");
        }
        if (!ByteBufUtil.isText(buf, index, len, CharsetUtil.UTF_8)) {
            throw new ProtocolException(ErrorCode.BAD_FRAME, "frame is not valid UTF-8");
        }
        byte[] scratch = SCRATCH.get();
        if (scratch.length < len) {
            scratch = new byte[Math.max(len, scratch.length * 2)];
            if (scratch.length <= 1 << 20) {
                SCRATCH.set(scratch);
            }
        }
        buf.getBytes(index, scratch, 0, len);
        return parse(scratch, len);
    }

    /** Parses a frame body held in a byte array. */
    public Frame parse(byte[] bytes) throws ProtocolException {
        if (bytes.length == 0) {
            throw new ProtocolException(ErrorCode.BAD_FRAME, "empty frame");
        }
        return parse(bytes, bytes.length);
    }

    private Frame parse(byte[] buf, int len) throws ProtocolException {
        Fields f = new Fields();
        try (JsonParser p = Json.FACTORY.createParser(buf, 0, len)) {
            if (p.nextToken() != JsonToken.START_OBJECT) {
                throw new ProtocolException(ErrorCode.BAD_FRAME, "frame is not a JSON object");
            }
            JsonToken t;
            while ((t = p.nextToken()) == JsonToken.FIELD_NAME) {
                String name = p.currentName();
                JsonToken v = p.nextToken();
                f.read(name, v, p, buf);
            }
            if (t != JsonToken.END_OBJECT || p.nextToken() != null) {
                throw new ProtocolException(ErrorCode.BAD_FRAME, "trailing content after the JSON object");
            }
        } catch (StreamConstraintsException e) {
            throw new ProtocolException(ErrorCode.BAD_FRAME, "frame too deeply nested or too large: "
                    + e.getOriginalMessage());
        } catch (IOException e) {
            String msg = e instanceof com.fasterxml.jackson.core.JsonProcessingException jpe
                    ? jpe.getOriginalMessage() : e.getMessage();
            throw new ProtocolException(ErrorCode.BAD_FRAME, "invalid JSON: " + msg);
        }
        if (f.op == null) {
            throw new ProtocolException(ErrorCode.MISSING_FIELD, "missing field 'op'");
        }
        return clientFrames ? client(f) : server(f);
    }

    private static ClientFrame client(Fields f) throws ProtocolException {
        String op = f.op;
        switch (op) {
            case "hello": {
                int v = f.integer("v", op);
                return new ClientFrame.Hello(v, f.name(op), Optional.ofNullable(f.token));
            }
            case "define": {
                String type = f.type(op);
                Optional<Schema> schema = Optional.empty();
                if (f.schema != null && !"null".equals(f.schema.toString())) {
                    JsonNode node;
                    try {
                        node = Json.MAPPER.readTree(f.schema.bytes());
                    } catch (IOException e) {
                        throw new ProtocolException(ErrorCode.INVALID_SCHEMA, "schema is not JSON", type);
                    }
                    schema = Optional.of(Schema.fromJson(node, type));
                }
                return new ClientFrame.Define(type, schema.isPresent() ? Optional.of(f.schema) : Optional.empty(),
                        schema, Boolean.TRUE.equals(f.latest), f.doc == null ? "" : f.doc);
            }
            case "sub": {
                String sid = f.required(f.sid, "sid", op);
                String typeText = f.required(f.type, "type", op);
                TypePattern type;
                try {
                    type = TypePattern.parse(typeText);
                } catch (IllegalArgumentException e) {
                    throw new ProtocolException(ErrorCode.INVALID_FIELD, op + ": " + e.getMessage(), sid);
                }
                return new ClientFrame.Sub(sid, type, f.pattern(f.from, "from", op, sid), Boolean.TRUE.equals(f.self));
            }
            case "unsub":
                return new ClientFrame.Unsub(f.required(f.sid, "sid", op));
            case "pub": {
                String ref = f.mid != null ? f.mid.text() : op;
                String type = f.type(op, ref);
                RawJson data = f.object(f.data, "data", op, ref);
                return new ClientFrame.Pub(type, data, f.pattern(f.to, "to", op, ref), Optional.ofNullable(f.mid),
                        Boolean.TRUE.equals(f.ack));
            }
            case "query": {
                Id qid = f.id(f.qid, "qid", op);
                String type = f.type(op, qid.text());
                RawJson data = f.object(f.data, "data", op, qid.text());
                return new ClientFrame.Query(type, data, f.pattern(f.to, "to", op, qid.text()), qid);
            }
            case "reply": {
                Id qid = f.id(f.qid, "qid", op);
                String to = f.required(f.to, "to", qid.text());
                if (!Names.isValidName(to)) {
                    throw new ProtocolException(ErrorCode.INVALID_FIELD, "reply: invalid name in 'to'", qid.text());
                }
                return new ClientFrame.Reply(qid, to, f.object(f.data, "data", op, qid.text()));
            }
            case "catalog":
                return new ClientFrame.Catalog(f.id(f.qid, "qid", op));
            case "ping":
                return new ClientFrame.Ping(f.t == null ? RawJson.of("null") : f.t);
            default:
                throw new ProtocolException(ErrorCode.UNKNOWN_OP, "unknown op '" + truncate(op) + "'", truncate(op));
        }
    }

    private static ServerFrame server(Fields f) throws ProtocolException {
        String op = f.op;
        switch (op) {
            case "welcome":
                return new ServerFrame.Welcome(f.integer("v", op), f.required(f.name, "name", op),
                        f.session == null ? "" : f.session, f.server == null ? "" : f.server,
                        f.maxFrame == null ? 1 << 20 : f.maxFrame.intValue(),
                        f.idleTimeoutMs == null ? 0 : f.idleTimeoutMs);
            case "msg":
                return new ServerFrame.Msg(f.required(f.type, "type", op), f.required(f.from, "from", op),
                        Optional.ofNullable(f.to), f.ts == null ? 0 : f.ts, f.seq == null ? 0 : f.seq,
                        f.data == null ? RawJson.EMPTY_OBJECT : f.data, Optional.ofNullable(f.mid),
                        Optional.ofNullable(f.qid));
            case "reply":
                return new ServerFrame.Reply(f.id(f.qid, "qid", op), f.from == null ? "" : f.from,
                        f.data == null ? RawJson.EMPTY_OBJECT : f.data);
            case "ack":
                return new ServerFrame.Ack(f.id(f.mid, "mid", op), f.delivered == null ? 0 : f.delivered.intValue());
            case "catalog":
                return new ServerFrame.Catalog(f.id(f.qid, "qid", op), catalogEntries(f.types));
            case "error":
                return new ServerFrame.Error(f.required(f.code, "code", op), f.message == null ? "" : f.message,
                        Optional.ofNullable(f.ref));
            case "pong":
                return new ServerFrame.Pong(f.t == null ? RawJson.of("null") : f.t);
            default:
                throw new ProtocolException(ErrorCode.UNKNOWN_OP, "unknown op '" + truncate(op) + "'", truncate(op));
        }
    }

    private static List<ServerFrame.CatalogEntry> catalogEntries(RawJson types) throws ProtocolException {
        List<ServerFrame.CatalogEntry> out = new ArrayList<>();
        if (types == null) {
            return out;
        }
        try {
            for (JsonNode n : Json.MAPPER.readTree(types.bytes())) {
                JsonNode schema = n.get("schema");
                out.add(new ServerFrame.CatalogEntry(n.path("type").asText(),
                        schema == null || schema.isNull() ? Optional.empty()
                                : Optional.of(RawJson.wrap(Json.MAPPER.writeValueAsBytes(schema))),
                        n.path("latest").asBoolean(false), n.path("doc").asText(""),
                        strings(n.path("publishers")), strings(n.path("subscribers"))));
            }
        } catch (IOException e) {
            throw new ProtocolException(ErrorCode.BAD_FRAME, "catalog: bad types list");
        }
        return out;
    }

    private static List<String> strings(JsonNode n) {
        List<String> out = new ArrayList<>();
        n.forEach(x -> out.add(x.asText()));
        return out;
    }

    static String truncate(String s) {
        return s.length() > 64 ? s.substring(0, 64) + "..." : s;
    }

    /** The fields of one frame as read; absent ones stay null. */
    private static final class Fields {
        String op;
        String name;
        String token;
        String type;
        String doc;
        String sid;
        String to;
        String from;
        String session;
        String server;
        String code;
        String message;
        String ref;
        Boolean latest;
        Boolean ack;
        Boolean self;
        Long v;
        Long maxFrame;
        Long idleTimeoutMs;
        Long ts;
        Long seq;
        Long delivered;
        Id mid;
        Id qid;
        RawJson data;
        RawJson schema;
        RawJson t;
        RawJson types;

        void read(String field, JsonToken v, JsonParser p, byte[] buf) throws IOException, ProtocolException {
            switch (field) {
                case "op" -> op = string(field, v, p);
                case "name" -> name = string(field, v, p);
                case "token" -> token = string(field, v, p);
                case "type" -> type = string(field, v, p);
                case "doc" -> doc = string(field, v, p);
                case "sid" -> sid = string(field, v, p);
                case "to" -> to = string(field, v, p);
                case "from" -> from = string(field, v, p);
                case "session" -> session = string(field, v, p);
                case "server" -> server = string(field, v, p);
                case "code" -> code = string(field, v, p);
                case "message" -> message = string(field, v, p);
                case "ref" -> ref = string(field, v, p);
                case "latest" -> latest = bool(field, v);
                case "ack" -> ack = bool(field, v);
                case "self" -> self = bool(field, v);
                case "v" -> this.v = number(field, v, p);
                case "maxFrame" -> maxFrame = number(field, v, p);
                case "idleTimeoutMs" -> idleTimeoutMs = number(field, v, p);
                case "ts" -> ts = number(field, v, p);
                case "seq" -> seq = number(field, v, p);
                case "delivered" -> delivered = number(field, v, p);
                case "mid" -> mid = id(field, v, p);
                case "qid" -> qid = id(field, v, p);
                case "data" -> data = raw(v, p, buf);
                case "schema" -> schema = raw(v, p, buf);
                case "t" -> t = raw(v, p, buf);
                case "types" -> types = raw(v, p, buf);
                default -> p.skipChildren();
            }
        }

        private String string(String field, JsonToken v, JsonParser p) throws IOException, ProtocolException {
            if (v == JsonToken.VALUE_NULL) {
                return null;
            }
            if (v != JsonToken.VALUE_STRING) {
                p.skipChildren();
                throw new ProtocolException(ErrorCode.INVALID_FIELD, "field '" + field + "' must be a string",
                        op == null ? null : truncate(op));
            }
            return p.getText();
        }

        private Boolean bool(String field, JsonToken v) throws ProtocolException {
            return switch (v) {
                case VALUE_TRUE -> Boolean.TRUE;
                case VALUE_FALSE, VALUE_NULL -> Boolean.FALSE;
                default -> throw new ProtocolException(ErrorCode.INVALID_FIELD,
                        "field '" + field + "' must be a boolean", op == null ? null : truncate(op));
            };
        }

        private Long number(String field, JsonToken v, JsonParser p) throws IOException, ProtocolException {
            if (v == JsonToken.VALUE_NULL) {
                return null;
            }
            if (v != JsonToken.VALUE_NUMBER_INT || p.getNumberType() == JsonParser.NumberType.BIG_INTEGER) {
                p.skipChildren();
                throw new ProtocolException(ErrorCode.INVALID_FIELD, "field '" + field + "' must be an integer",
                        op == null ? null : truncate(op));
            }
            return p.getLongValue();
        }

        private Id id(String field, JsonToken v, JsonParser p) throws IOException, ProtocolException {
            if (v == JsonToken.VALUE_STRING) {
                String s = p.getText();
                if (s.length() > 256) {
                    throw new ProtocolException(ErrorCode.INVALID_FIELD, "field '" + field + "' is too long");
                }
                return Id.of(s);
            }
            if (v == JsonToken.VALUE_NUMBER_INT && p.getNumberType() != JsonParser.NumberType.BIG_INTEGER) {
                return Id.of(p.getLongValue());
            }
            if (v == JsonToken.VALUE_NULL) {
                return null;
            }
            p.skipChildren();
            throw new ProtocolException(ErrorCode.INVALID_FIELD, "field '" + field + "' must be a string or integer",
                    op == null ? null : truncate(op));
        }

        private static RawJson raw(JsonToken v, JsonParser p, byte[] buf) throws IOException {
            switch (v) {
                case START_OBJECT, START_ARRAY -> {
                    int start = (int) p.currentTokenLocation().getByteOffset();
                    p.skipChildren();
                    int end = (int) p.currentLocation().getByteOffset();
                    return RawJson.wrap(Arrays.copyOfRange(buf, start, end));
                }
                case VALUE_STRING -> {
                    byte[] q = JsonStringEncoder.getInstance().quoteAsUTF8(p.getText());
                    byte[] out = new byte[q.length + 2];
                    out[0] = '"';
                    System.arraycopy(q, 0, out, 1, q.length);
                    out[out.length - 1] = '"';
                    return RawJson.wrap(out);
                }
                default -> {
                    return RawJson.of(p.getText());
                }
            }
        }

        String required(String value, String field, String ref) throws ProtocolException {
            if (value == null) {
                throw new ProtocolException(ErrorCode.MISSING_FIELD, op + ": missing field '" + field + "'", ref);
            }
            return value;
        }

        Id id(Id value, String field, String ref) throws ProtocolException {
            if (value == null) {
                throw new ProtocolException(ErrorCode.MISSING_FIELD, op + ": missing field '" + field + "'", ref);
            }
            return value;
        }

        int integer(String field, String ref) throws ProtocolException {
            if (v == null) {
                throw new ProtocolException(ErrorCode.MISSING_FIELD, op + ": missing field '" + field + "'", ref);
            }
            return (int) Math.max(Integer.MIN_VALUE, Math.min(Integer.MAX_VALUE, v));
        }

        String name(String ref) throws ProtocolException {
            String n = required(name, "name", ref);
            if (!Names.isValidName(n)) {
                throw new ProtocolException(ErrorCode.INVALID_FIELD, op + ": invalid name '" + truncate(n) + "'", ref);
            }
            return n;
        }

        String type(String ref) throws ProtocolException {
            return type(ref, ref);
        }

        String type(String opName, String ref) throws ProtocolException {
            String t = required(type, "type", ref);
            if (!Names.isValidType(t)) {
                throw new ProtocolException(ErrorCode.INVALID_FIELD, op + ": invalid type '" + truncate(t) + "'", ref);
            }
            return t;
        }

        RawJson object(RawJson value, String field, String opName, String ref) throws ProtocolException {
            if (value == null) {
                throw new ProtocolException(ErrorCode.MISSING_FIELD, op + ": missing field '" + field + "'", ref);
            }
            if (!value.isObject()) {
                throw new ProtocolException(ErrorCode.INVALID_FIELD, op + ": field '" + field + "' must be an object",
                        ref);
            }
            return value;
        }

        Optional<NamePattern> pattern(String value, String field, String opName, String ref)
                throws ProtocolException {
            if (value == null) {
                return Optional.empty();
            }
            try {
                return Optional.of(NamePattern.parse(value));
            } catch (IllegalArgumentException e) {
                throw new ProtocolException(ErrorCode.INVALID_FIELD, op + ": field '" + field + "': "
                        + e.getMessage(), ref);
            }
        }
    }
}
