/** Simulated CAN device nodes (motor controller, sonar, bumpers, head, battery) stepping on simulated time. */
package org.robograph.sim.devices;
