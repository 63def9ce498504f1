/** Hardware servers: CAN device frames to and from JIPC messages (base with odometry and heartbeat supervision, sonar, head, battery). */
package org.robograph.agent.hw;
