/** Differential-drive kinematics with per-wheel velocity and acceleration limits; pure math, no world. */
package org.robograph.sim.kinematics;
