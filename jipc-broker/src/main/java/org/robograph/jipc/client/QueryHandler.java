package org.robograph.jipc.client;

import java.util.Map;

/** Answers queries: the returned map is sent back as the reply's {@code data}. */
@FunctionalInterface
public interface QueryHandler {
    Map<String, ?> answer(Message query) throws Exception;
}
