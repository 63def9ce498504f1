package org.robograph.ide.editor;

import org.robograph.nets.model.Action;

/** The kinds of action the forms edit, in menu order. */
public enum ActionKind {
    PUBLISH("Publish"), SET("Set variable"), START_TIMER("Start timer"), STOP_TIMER("Stop timer"),
    RUN("Run net"), CANCEL("Cancel net"), LOG("Log");

    private final String label;

    ActionKind(String label) {
        this.label = label;
    }

    public String label() {
        return label;
    }

    public static ActionKind of(Action a) {
        if (a instanceof Action.Publish) {
            return PUBLISH;
        } else if (a instanceof Action.SetVariable) {
            return SET;
        } else if (a instanceof Action.StartTimer) {
            return START_TIMER;
        } else if (a instanceof Action.StopTimer) {
            return STOP_TIMER;
        } else if (a instanceof Action.RunNet) {
            return RUN;
        } else if (a instanceof Action.CancelNet) {
            return CANCEL;
        }
        return LOG;
    }
}
