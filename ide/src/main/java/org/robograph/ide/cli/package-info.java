/** {@code ./robograph ide}: command line of the IDE. */
package org.robograph.ide.cli;
