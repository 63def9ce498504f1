/** The editor's Analyze command: the analyzer's problems as a list, and a player for their firing sequences. */
package org.robograph.ide.editor.analysis;
