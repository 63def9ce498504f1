/** Simulated sensors by ray casting against walls, obstacles and people: sonar ring, 2D laser, person detector. */
package org.robograph.sim.sensors;
