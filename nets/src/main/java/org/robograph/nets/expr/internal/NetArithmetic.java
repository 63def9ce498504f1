package org.robograph.nets.expr.internal;

import org.apache.commons.jexl3.JexlArithmetic;

/**
 * Strict JEXL arithmetic (null operands fail), except that {@code /} on integers that do not divide
 * evenly gives the real quotient: {@code 5 / 2} is 2.5, as a robot programmer expects of a number type.
 */
public final class NetArithmetic extends JexlArithmetic {
    public NetArithmetic() {
        super(true);
    }

    @Override
    public Object divide(Object left, Object right) {
        Object quotient = super.divide(left, right);
        if (isIntegral(left) && isIntegral(right) && isIntegral(quotient)) {
            long l = ((Number) left).longValue();
            long r = ((Number) right).longValue();
            if (r != 0 && l % r != 0) {
                return (double) l / r;
            }
        }
        return quotient;
    }

    private static boolean isIntegral(Object o) {
        return o instanceof Integer || o instanceof Long || o instanceof Short || o instanceof Byte;
    }
}
