/** Receive-side plumbing shared by the bus implementations; not API. */
package org.robograph.agent.can.internal;
