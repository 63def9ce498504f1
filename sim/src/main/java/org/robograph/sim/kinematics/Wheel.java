package org.robograph.sim.kinematics;

/** The two driven wheels. */
public enum Wheel { LEFT, RIGHT }
