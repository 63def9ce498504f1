/** Running simulations: the stepping loop on the simulated clock, the simulator's JIPC side, robots with their agents, {@code run NET --sim}. */
package org.robograph.sim.run;
