/** The Java client of JIPC: {@link org.robograph.jipc.client.JipcClient}, reconnecting, with handlers run off the I/O thread. Never imports the broker. */
package org.robograph.jipc.client;
