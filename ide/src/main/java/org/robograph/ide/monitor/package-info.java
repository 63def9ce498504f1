/** The live monitor: follows every dispatcher's Petri_Net_Status over JIPC, with snapshots for late attach. */
package org.robograph.ide.monitor;
