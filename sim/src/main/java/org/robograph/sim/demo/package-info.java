/** {@code ./robograph demo}: broker, simulated fleet, agents and fleet dispatcher in one run, with live status and a summary. */
package org.robograph.sim.demo;
