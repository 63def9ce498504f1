/** The {@code ./robograph agent} command line. */
package org.robograph.agent.cli;
