/** Crash recovery: the dispatcher's instance state on disk, replaced atomically at every consistent point. */
package org.robograph.dispatch.journal;
