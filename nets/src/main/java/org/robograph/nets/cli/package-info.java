/** The {@code nets} command line (picocli): {@code validate} and {@code format}, run by {@code ./robograph}. */
package org.robograph.nets.cli;
