package org.robograph.dispatch;

import java.util.List;
import java.util.Optional;
import org.robograph.nets.model.Action;
import org.robograph.nets.model.Expr;
import org.robograph.nets.model.NamedExpr;
import org.robograph.nets.model.Transition;
import org.robograph.nets.model.Trigger;

/** Small helpers to build test nets. */
public final class Nets {
    private Nets() {
    }

    public static Action.Publish publish(String type, String... fieldExprs) {
        NamedExpr[] f = new NamedExpr[fieldExprs.length / 2];
        for (int i = 0; i < f.length; i++) {
            f[i] = NamedExpr.of(fieldExprs[2 * i], fieldExprs[2 * i + 1]);
        }
        return Action.Publish.of(type, f);
    }

    public static Action.SetVariable set(String var, String expr) {
        return new Action.SetVariable(var, Expr.of(expr));
    }

    public static Action.StartTimer startTimer(String name, String seconds) {
        return new Action.StartTimer(name, Expr.of(seconds));
    }

    public static Action.LogMessage log(String expr) {
        return new Action.LogMessage(Expr.of(expr));
    }

    public static Action.RunNet runChild(String net, String idExpr, String... args) {
        NamedExpr[] a = new NamedExpr[args.length / 2];
        for (int i = 0; i < a.length; i++) {
            a[i] = NamedExpr.of(args[2 * i], args[2 * i + 1]);
        }
        return new Action.RunNet(net, Optional.of(Expr.of(idExpr)), Optional.empty(), Optional.empty(), Optional.empty(),
                List.of(a));
    }

    public static Action.CancelNet cancel(String idExpr) {
        return new Action.CancelNet(Expr.of(idExpr));
    }

    public static Trigger.OnMessage on(String type) {
        return Trigger.OnMessage.of(type);
    }

    public static Trigger.OnMessage on(String type, String from) {
        return new Trigger.OnMessage(type, Optional.of(from));
    }

    public static Trigger.OnTimer onTimer(String name) {
        return new Trigger.OnTimer(name);
    }

    public static Transition transition(String id, int priority, Trigger trigger, String guard, Action... actions) {
        return new Transition(id, id, Optional.empty(), priority, Optional.ofNullable(trigger),
                Optional.ofNullable(guard).map(Expr::of), List.of(actions));
    }
}
