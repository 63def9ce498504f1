/** Net files (format version 1): a hardened reader that reports every problem with file:line:column, and a canonical writer. */
package org.robograph.nets.xml;
