/** The HTTP/WebSocket gateway: the web monitor's static page and JIPC over WebSocket on {@code /ws}. */
package org.robograph.jipc.web;
