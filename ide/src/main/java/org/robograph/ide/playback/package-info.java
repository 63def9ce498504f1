/** The play-logger: an index over {@code *.log.xml} files, markings at any event, playing and seeking (view model and view). */
package org.robograph.ide.playback;
