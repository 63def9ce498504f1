/** JIPC wire protocol version 1: immutable frames, the length-prefixed codec and the JSON op parser; knows nothing of the server. */
package org.robograph.jipc.protocol;
