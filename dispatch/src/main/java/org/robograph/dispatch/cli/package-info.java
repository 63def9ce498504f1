/** The command lines {@code ./robograph dispatch|run|log}. */
package org.robograph.dispatch.cli;
