/** The robot's CAN device protocol (docs/device-protocol.md): node ids, message codecs, heartbeat supervision. */
package org.robograph.agent.can.device;
