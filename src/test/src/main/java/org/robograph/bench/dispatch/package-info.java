/** {@code ./robograph bench dispatch}: JMH benchmarks of the net interpreter and dispatcher. */
package org.robograph.bench.dispatch;
