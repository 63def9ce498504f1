/** The dispatcher: one event loop owning a robot's task instances, their queues, timers and status events. */
package org.robograph.dispatch;
