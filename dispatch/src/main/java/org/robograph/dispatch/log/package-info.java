/** The dispatcher log {@code *.log.xml}: an append-only writer with rotation, and a streaming reader that survives a crash. */
package org.robograph.dispatch.log;
