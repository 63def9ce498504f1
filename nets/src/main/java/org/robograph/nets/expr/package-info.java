/** The sandboxed expression language of nets: a facade over Apache Commons JEXL 3, compiled once per source. */
package org.robograph.nets.expr;
