/** The offline runner: a net on the in-memory bus in virtual time, fed by an events file, traced as JSON lines. */
package org.robograph.dispatch.runner;
