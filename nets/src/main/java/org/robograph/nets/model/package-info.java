/** The immutable net model of NET-FORMAT.md version 1, and the one enabling/firing rule over {@link org.robograph.nets.model.Marking}. */
package org.robograph.nets.model;
