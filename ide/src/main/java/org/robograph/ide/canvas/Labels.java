package org.robograph.ide.canvas;

import java.util.ArrayList;
import java.util.List;
import java.util.stream.Collectors;
import org.robograph.ide.editor.document.NetNode;
import org.robograph.ide.editor.document.PlaceNode;
import org.robograph.ide.editor.document.TransitionNode;
import org.robograph.nets.model.Action;
import org.robograph.nets.model.Trigger;

/** Short text forms of actions and conditions, as drawn beside a node. */
public final class Labels {
    private static final int MAX = 40;

    private Labels() {
    }

    /** The detail lines under a node's name: trigger and guard, then one line per action. */
    public static List<String> details(NetNode n) {
        List<String> lines = new ArrayList<>();
        if (n instanceof TransitionNode t) {
            String cond = t.trigger().map(Labels::trigger).orElse("");
            if (t.guard().isPresent()) {
                cond += (cond.isEmpty() ? "" : " ") + "[" + t.guard().get().source() + "]";
            }
            if (!cond.isEmpty()) {
                lines.add(cut(cond));
            }
        }
        for (Action a : n.actions()) {
            lines.add(cut(shortForm(a)));
        }
        return lines;
    }

    public static String trigger(Trigger trigger) {
        if (trigger instanceof Trigger.OnMessage m) {
            return "on " + m.type() + m.from().map(f -> " from " + f).orElse("");
        }
        return "on timer " + ((Trigger.OnTimer) trigger).name();
    }

    public static String shortForm(Action action) {
        if (action instanceof Action.Publish p) {
            return "! " + p.type() + "(" + p.fields().stream().map(f -> f.name()).collect(Collectors.joining(", "))
                    + ")" + p.to().map(t -> " to " + t.source()).orElse("");
        } else if (action instanceof Action.SetVariable s) {
            return s.variable() + " := " + s.value().source();
        } else if (action instanceof Action.StartTimer s) {
            return "start " + s.name() + " (" + s.seconds().source() + " s)";
        } else if (action instanceof Action.StopTimer s) {
            return "stop " + s.name();
        } else if (action instanceof Action.RunNet r) {
            return "run " + r.net() + "(" + r.args().stream().map(f -> f.name()).collect(Collectors.joining(", "))
                    + ")";
        } else if (action instanceof Action.CancelNet c) {
            return "cancel " + c.id().source();
        }
        return "log " + ((Action.LogMessage) action).message().source();
    }

    public static String kindWord(NetNode n) {
        return n instanceof PlaceNode ? "place" : "transition";
    }

    private static String cut(String s) {
        return s.length() <= MAX ? s : s.substring(0, MAX - 1) + "…";
    }
}
