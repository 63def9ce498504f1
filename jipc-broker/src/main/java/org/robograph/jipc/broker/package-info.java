/**
 * The JIPC broker: {@link org.robograph.jipc.broker.BrokerServer} (bootstrap),
 * {@link org.robograph.jipc.broker.BrokerInitializer} (the pipeline), {@link org.robograph.jipc.broker.BrokerHandler}
 * (connection lifecycle) and {@link org.robograph.jipc.broker.Broker} (routing, catalog, metrics), which works on
 * parsed frames only so another transport (WebSocket) can reuse it.
 */
package org.robograph.jipc.broker;
