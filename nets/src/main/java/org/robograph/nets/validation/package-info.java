/** Semantic checks of a net (ids, arcs, expressions, types, timers) that name the offending element. */
package org.robograph.nets.validation;
