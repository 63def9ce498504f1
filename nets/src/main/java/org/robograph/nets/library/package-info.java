/** The standard task library (built in, from the jar) and user folders of net files, looked up by net name. */
package org.robograph.nets.library;
