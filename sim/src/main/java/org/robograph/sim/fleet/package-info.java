/** The fleet level: the coordinating dispatcher {@code fleet/dispatch}, its generated surveillance net, the intrusion detector. */
package org.robograph.sim.fleet;
