/** The editor's mutable net document, its elements and the undoable commands that change it. */
package org.robograph.ide.editor.document;
