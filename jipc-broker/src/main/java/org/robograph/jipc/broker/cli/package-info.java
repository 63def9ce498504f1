/** The {@code ./robograph broker} command line: run a broker, hash a token, read a broker's metrics. */
package org.robograph.jipc.broker.cli;
