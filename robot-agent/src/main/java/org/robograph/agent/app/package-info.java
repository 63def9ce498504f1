/** The agent process: module plumbing on JIPC (one client per module), robot time, the JIPC bus for the dispatcher, assembly. */
package org.robograph.agent.app;
