/** {@code ./robograph bench sim}: simulator speed and loopback CAN bus frame rate. */
package org.robograph.bench.sim;
