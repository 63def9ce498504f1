package org.robograph.jipc.web;

import java.nio.file.Path;
import java.util.List;
import java.util.Objects;
import java.util.Optional;

/**
 * How the web gateway is started.
 *
 * @param port           HTTP port; 0 picks a free one
 * @param allowedOrigins origins (e.g. {@code https://ops.example.org}) whose pages may open {@code /ws}
 *                       besides the gateway's own origin
 * @param world          a world map (YAML or JSON) served as {@code /world.json} for the fleet map
 * @param nets           a folder of {@code NAME.net.xml} (or {@code NAME.xml}) files served as
 *                       {@code /nets/NAME.net.xml}, from which the page draws running nets
 */
public record WebConfig(int port, List<String> allowedOrigins, Optional<Path> world, Optional<Path> nets) {
    public WebConfig {
        allowedOrigins = List.copyOf(allowedOrigins);
        Objects.requireNonNull(world);
        Objects.requireNonNull(nets);
    }

    /** Only the gateway's own origin, no world, no nets. */
    public static WebConfig of(int port) {
        return new WebConfig(port, List.of(), Optional.empty(), Optional.empty());
    }

    public WebConfig withWorld(Path file) {
        return new WebConfig(port, allowedOrigins, Optional.of(file), nets);
    }

    public WebConfig withNets(Path folder) {
        return new WebConfig(port, allowedOrigins, world, Optional.of(folder));
    }

    public WebConfig withOrigins(List<String> origins) {
        return new WebConfig(port, origins, world, nets);
    }
}
