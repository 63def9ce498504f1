package org.robograph.nets.analysis;

import java.util.List;
import java.util.Map;

/**
 * A reachable marking and a shortest firing sequence (transition ids) from the initial marking to it.
 *
 * @param marking non-empty places and their token counts, in declaration order
 */
public record Witness(Map<String, Long> marking, List<String> sequence) {
    public Witness {
        marking = java.util.Collections.unmodifiableMap(new java.util.LinkedHashMap<>(marking));
        sequence = List.copyOf(sequence);
    }
}
