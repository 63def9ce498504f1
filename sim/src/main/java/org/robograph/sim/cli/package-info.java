/** Command lines of the simulator: a simulated robot in its own process, serving its CAN bus over socketcand. */
package org.robograph.sim.cli;
