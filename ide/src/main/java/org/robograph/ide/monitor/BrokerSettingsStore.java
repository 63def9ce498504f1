package org.robograph.ide.monitor;

import java.io.IOException;
import java.io.Reader;
import java.io.UncheckedIOException;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.PosixFilePermissions;
import java.util.Optional;
import java.util.Properties;

/** Where the broker settings are remembered between IDE sessions. */
public interface BrokerSettingsStore {
    /** What was saved last, if anything. */
    Optional<BrokerSettings> load();

    void save(BrokerSettings settings);

    /** {@code ~/.robograph/broker.properties} (or under {@code -Drobograph.home}), readable only by the user. */
    static BrokerSettingsStore inUserHome() {
        String home = System.getProperty("robograph.home", System.getProperty("user.home") + "/.robograph");
        return file(Path.of(home, "broker.properties"));
    }

    static BrokerSettingsStore file(Path file) {
        return new BrokerSettingsStore() {
            @Override
            public Optional<BrokerSettings> load() {
                if (!Files.isRegularFile(file)) {
                    return Optional.empty();
                }
                Properties p = new Properties();
                try (Reader r = Files.newBufferedReader(file, StandardCharsets.UTF_8)) {
                    p.load(r);
                } catch (IOException | IllegalArgumentException e) {
                    return Optional.empty();
                }
                return Optional.of(new BrokerSettings(p.getProperty("address", BrokerSettings.DEFAULTS.address()),
                        p.getProperty("name", BrokerSettings.DEFAULTS.name()), p.getProperty("token", "")));
            }

            @Override
            public void save(BrokerSettings s) {
                Properties p = new Properties();
                p.setProperty("address", s.address());
                p.setProperty("name", s.name());
                p.setProperty("token", s.token());
                try {
                    Files.createDirectories(file.toAbsolutePath().getParent());
                    if (!Files.exists(file)) {
                        Files.createFile(file);
                        try {
                            Files.setPosixFilePermissions(file, PosixFilePermissions.fromString("rw-------"));
                        } catch (UnsupportedOperationException e) {
                            // not a POSIX file system: the user's config folder protects it
                        }
                    }
                    try (Writer w = Files.newBufferedWriter(file, StandardCharsets.UTF_8)) {
                        p.store(w, "RoboGraph IDE: the monitor's broker settings");
                    }
                } catch (IOException e) {
                    throw new UncheckedIOException("cannot remember the broker settings in " + file, e);
                }
            }
        };
    }

    /** Kept in memory only: tests and sessions that must not touch the user's files. */
    static BrokerSettingsStore inMemory() {
        return new BrokerSettingsStore() {
            private BrokerSettings saved;

            @Override
            public Optional<BrokerSettings> load() {
                return Optional.ofNullable(saved);
            }

            @Override
            public void save(BrokerSettings settings) {
                saved = settings;
            }
        };
    }
}
