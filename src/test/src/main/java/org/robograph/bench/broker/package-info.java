/** {@code ./robograph bench broker}: JIPC against Mosquitto and NATS with one harness. */
package org.robograph.bench.broker;
