/** The one seam between a dispatcher and the world: {@link org.robograph.dispatch.bus.Bus}, in memory or over JIPC. */
package org.robograph.dispatch.bus;
