/** The net editor: its views and view models (canvas interaction, properties, problems, files). */
package org.robograph.ide.editor;
