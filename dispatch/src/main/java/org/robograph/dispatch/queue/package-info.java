/** The serial slot of a dispatcher: priority queue, preemption and the resume order of suspended tasks. */
package org.robograph.dispatch.queue;
