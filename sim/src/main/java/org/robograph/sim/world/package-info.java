/** The simulated world: map from YAML, scripted people, the fixed-step {@link org.robograph.sim.world.SimWorld} and its clock. */
package org.robograph.sim.world;
