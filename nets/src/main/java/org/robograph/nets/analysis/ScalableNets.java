package org.robograph.nets.analysis;

import org.robograph.nets.model.PetriNet;
import org.robograph.nets.model.PetriNetBuilder;

/**
 * Families of 1-safe nets whose reachable state counts have closed forms, for tests and benchmarks.
 * All are binary task nets without final places.
 */
public final class ScalableNets {
    private ScalableNets() {
    }

    /**
     * The Model Checking Contest's dining philosophers ({@code Philosophers-PT-N}): 5 places and 5
     * transitions per philosopher, forks taken in either order. {@code 3^N} reachable markings; deadlocks
     * (every philosopher holding one fork) are reachable.
     */
    public static PetriNet philosophers(int n) {
        PetriNetBuilder b = PetriNet.builder("PHILOSOPHERS_" + n);
        for (int i = 1; i <= n; i++) {
            b.markedPlace("Think_" + i).markedPlace("Fork_" + i).place("Catch1_" + i).place("Catch2_" + i).place("Eat_" + i);
        }
        for (int i = 1; i <= n; i++) {
            String left = "Fork_" + (i == 1 ? n : i - 1);
            String right = "Fork_" + i;
            b.transition("FF1a_" + i).arc("Think_" + i, "FF1a_" + i).arc(left, "FF1a_" + i).arc("FF1a_" + i, "Catch1_" + i);
            b.transition("FF1b_" + i).arc("Think_" + i, "FF1b_" + i).arc(right, "FF1b_" + i).arc("FF1b_" + i, "Catch2_" + i);
            b.transition("FF2a_" + i).arc("Catch1_" + i, "FF2a_" + i).arc(right, "FF2a_" + i).arc("FF2a_" + i, "Eat_" + i);
            b.transition("FF2b_" + i).arc("Catch2_" + i, "FF2b_" + i).arc(left, "FF2b_" + i).arc("FF2b_" + i, "Eat_" + i);
            b.transition("End_" + i).arc("Eat_" + i, "End_" + i)
                    .arc("End_" + i, "Think_" + i).arc("End_" + i, left).arc("End_" + i, right);
        }
        return b.build();
    }

    /**
     * Mutual exclusion of {@code n} processes over one lock: idle → waiting → critical → idle.
     * {@code (n + 2)·2^(n−1)} reachable markings, no deadlock, live.
     */
    public static PetriNet mutex(int n) {
        PetriNetBuilder b = PetriNet.builder("MUTEX_" + n).markedPlace("lock");
        for (int i = 0; i < n; i++) {
            b.markedPlace("idle_" + i).place("wait_" + i).place("cs_" + i);
        }
        for (int i = 0; i < n; i++) {
            b.transition("request_" + i).chain("idle_" + i, "request_" + i, "wait_" + i);
            b.transition("enter_" + i).chain("wait_" + i, "enter_" + i, "cs_" + i).arc("lock", "enter_" + i);
            b.transition("leave_" + i).chain("cs_" + i, "leave_" + i, "idle_" + i).arc("leave_" + i, "lock");
        }
        return b.build();
    }

    /**
     * A token ring of {@code n} stations, each with a local bit it may flip at any time; the token moves
     * one station on. {@code n·2^n} reachable markings and {@code n·(n+1)·2^n} edges; {@code 3n} places.
     */
    public static PetriNet tokenRing(int n) {
        PetriNetBuilder b = PetriNet.builder("TOKEN_RING_" + n);
        for (int i = 0; i < n; i++) {
            if (i == 0) {
                b.markedPlace("token_0");
            } else {
                b.place("token_" + i);
            }
            b.markedPlace("off_" + i).place("on_" + i);
        }
        for (int i = 0; i < n; i++) {
            b.transition("pass_" + i).chain("token_" + i, "pass_" + i, "token_" + ((i + 1) % n));
            b.transition("set_" + i).chain("off_" + i, "set_" + i, "on_" + i);
            b.transition("reset_" + i).chain("on_" + i, "reset_" + i, "off_" + i);
        }
        return b.build();
    }
}
