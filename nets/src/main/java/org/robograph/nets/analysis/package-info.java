/**
 * Explicit state-space analysis of nets (binary semantics through the dispatcher's own
 * {@link org.robograph.nets.model.FiringRule}, and ordinary P/T semantics), properties with shortest
 * counterexamples, and P-/T-invariants.
 */
package org.robograph.nets.analysis;
