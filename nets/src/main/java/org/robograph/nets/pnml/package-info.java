/**
 * PNML (ISO/IEC 15909-2, P/T nets) import and export; RoboGraph's own parts travel in
 * {@code <toolspecific tool="RoboGraph" version="1">} so that a round trip keeps them.
 */
package org.robograph.nets.pnml;
