package org.robograph.agent.control;

import java.time.Duration;
import java.util.List;
import java.util.Map;
import org.robograph.agent.app.ModuleContext;
import org.robograph.agent.app.RobotModule;

/**
 * Speech ({@code robot/speech}): on {@code say_text{text}} it "speaks" (publishes {@code speech{text,
 * duration}} for displays) and, after the time the text takes to say, publishes {@code say_done{text}}.
 * Texts are spoken one after the other.
 */
public final class SpeechModule extends RobotModule {
    private double busyUntil = Double.NEGATIVE_INFINITY;

    public SpeechModule(ModuleContext context) {
        super(context, "speech");
    }

    /** Seconds to say {@code text}: 0.5 s plus 14 characters per second. */
    public static double duration(String text) {
        return 0.5 + text.length() / 14.0;
    }

    @Override
    protected void onStart() {
        define("speech", Map.of("text", "string", "duration", "number"), List.of("text"), false,
                "The robot starts saying a text (s to say it).");
        define("say_done", Map.of("text", "string"), List.of("text"), false, "The robot has finished saying a text.");
        on("say_text", m -> {
            String text = text(m.data(), "text").orElse("");
            double d = duration(text);
            double start = Math.max(now(), busyUntil);
            busyUntil = start + d;
            publish("speech", Map.of("text", text, "duration", d));
            after(Duration.ofNanos(Math.round((busyUntil - now()) * 1e9)), () -> publish("say_done", Map.of("text", text)));
        });
    }
}
