/** Classic CAN frames, filters and buses: in-process loopback, Linux SocketCAN through JNA. */
package org.robograph.agent.can;
