package org.robograph.dispatch.runner;

import com.fasterxml.jackson.core.JsonGenerator;
import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.core.type.TypeReference;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import java.math.BigDecimal;
import java.util.Map;
import java.util.Optional;

/** The JSON used by the runner, the journal and the log: plain maps and lists, one compact line. */
public final class Json {
    public static final ObjectMapper MAPPER = new ObjectMapper()
            .enable(JsonGenerator.Feature.WRITE_BIGDECIMAL_AS_PLAIN)
            .disable(SerializationFeature.FAIL_ON_EMPTY_BEANS);

    private Json() {
    }

    public static String write(Object value) {
        try {
            return MAPPER.writeValueAsString(value);
        } catch (JsonProcessingException e) {
            throw new IllegalArgumentException("cannot write JSON: " + e.getOriginalMessage(), e);
        }
    }

    public static Map<String, Object> readMap(String text) {
        try {
            return MAPPER.readValue(text, new TypeReference<Map<String, Object>>() { });
        } catch (JsonProcessingException e) {
            throw new IllegalArgumentException(e.getOriginalMessage(), e);
        }
    }

    /** The value of {@code text} read as JSON, or empty when it is not JSON. */
    public static Optional<Object> tryRead(String text) {
        try {
            return Optional.ofNullable(MAPPER.readValue(text, Object.class)).or(() -> Optional.of(NULL));
        } catch (JsonProcessingException e) {
            return Optional.empty();
        }
    }

    /** Marks a JSON {@code null} read by {@link #tryRead}. */
    public static final Object NULL = new Object();

    /** Seconds as a plain number: {@code 0}, {@code 1.5}, {@code 10}. */
    public static BigDecimal seconds(double s) {
        BigDecimal d = BigDecimal.valueOf(Math.round(s * 1e9) / 1e9).stripTrailingZeros();
        return d.scale() < 0 ? d.setScale(0) : d;
    }
}
