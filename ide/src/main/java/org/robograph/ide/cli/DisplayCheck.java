package org.robograph.ide.cli;

import java.util.Map;
import java.util.Optional;
import java.util.Properties;

/** Whether a window can be opened at all; a headless Linux box has no X11 or Wayland display. */
final class DisplayCheck {
    private DisplayCheck() {
    }

    /** Why no window can be shown, or empty when one can. */
    static Optional<String> problem(Map<String, String> env, Properties system) {
        if ("Monocle".equalsIgnoreCase(system.getProperty("glass.platform", ""))) {
            return Optional.empty();
        }
        String os = system.getProperty("os.name", "").toLowerCase();
        if (!os.contains("linux") && !os.contains("bsd")) {
            return Optional.empty();
        }
        if (blank(env.get("DISPLAY")) && blank(env.get("WAYLAND_DISPLAY"))) {
            return Optional.of("no display: neither DISPLAY nor WAYLAND_DISPLAY is set. Run the IDE on a desktop, "
                    + "over 'ssh -X', or under a virtual display: xvfb-run ./robograph ide");
        }
        return Optional.empty();
    }

    private static boolean blank(String s) {
        return s == null || s.isBlank();
    }
}
