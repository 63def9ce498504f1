package org.robograph.nets.analysis;

/**
 * Two transitions enabled in the same reachable marking and waiting on the same trigger: one event may
 * fire both (or, when they {@code conflict} over an input place, only the first by priority and
 * declaration order). When both are {@code guarded} the guards may exclude each other; check them.
 */
public record Race(String first, String second, String trigger, boolean conflict, boolean guarded, Witness witness) {
}
