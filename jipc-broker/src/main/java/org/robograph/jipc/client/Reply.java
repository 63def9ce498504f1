package org.robograph.jipc.client;

import java.util.Map;

/** The answer to a {@link JipcClient#query query}: who answered and the data. */
public record Reply(String from, Map<String, Object> data) {
    public Reply {
        data = java.util.Collections.unmodifiableMap(data);
    }
}
