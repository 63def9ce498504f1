/** The net interpreter: one {@link org.robograph.dispatch.engine.NetInstance} per running task, advanced only by its steps; time and timers behind {@link org.robograph.dispatch.engine.Scheduler}. */
package org.robograph.dispatch.engine;
