/** JEXL wiring behind {@link org.robograph.nets.expr.ExpressionEngine}: permissions, arithmetic, context, strict maps. */
package org.robograph.nets.expr.internal;
