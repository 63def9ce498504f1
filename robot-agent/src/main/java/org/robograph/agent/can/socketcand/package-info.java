/** CAN frames over TCP with the socketcand ASCII protocol (raw mode): a client bus and a server bridging a loopback network. */
package org.robograph.agent.can.socketcand;
