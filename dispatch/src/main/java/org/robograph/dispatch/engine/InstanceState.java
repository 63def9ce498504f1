package org.robograph.dispatch.engine;

/** Where a task is in its life. */
public enum InstanceState {
    /** Accepted, waiting for the serial slot. */
    QUEUED,
    RUNNING,
    /** Preempted by a higher-priority serial task: ignores events, timers paused. */
    SUSPENDED,
    ENDED
}
