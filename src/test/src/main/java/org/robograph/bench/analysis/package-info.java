/** {@code ./robograph bench analysis}: state-space exploration throughput and memory. */
package org.robograph.bench.analysis;
