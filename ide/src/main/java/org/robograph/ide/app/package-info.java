/** The application shell: the window, the mode switcher (editor, monitor, play-logger) and start options. */
package org.robograph.ide.app;
