/** {@code ./robograph bench fleet}: N simulated robots with their agents and the fleet dispatcher in one process, paced. */
package org.robograph.bench.fleet;
