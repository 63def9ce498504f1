package org.robograph.ide.monitor;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.PosixFilePermission;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The monitor's broker settings survive the session through the store it is given. */
class BrokerSettingsTest {
    @TempDir
    Path tmp;

    @Test
    void aNewSessionStartsWithTheSettingsOfTheLastConnect() {
        BrokerSettingsStore store = BrokerSettingsStore.inMemory();
        try (MonitorViewModel first = new MonitorViewModel(Runnable::run, store)) {
            assertThat(first.settings().addressProperty().get()).isEqualTo(BrokerSettings.DEFAULTS.address());
            first.settings().addressProperty().set("127.0.0.1:1"); // nothing listens: the connect fails, the settings stay
            first.settings().nameProperty().set("ide/alice");
            first.settings().tokenProperty().set("s3cret");
            first.connectWithSettings();
        }
        try (MonitorViewModel second = new MonitorViewModel(Runnable::run, store)) {
            assertThat(second.settings().addressProperty().get()).isEqualTo("127.0.0.1:1");
            assertThat(second.settings().nameProperty().get()).isEqualTo("ide/alice");
            assertThat(second.settings().tokenProperty().get()).isEqualTo("s3cret");
        }
    }

    @Test
    void theFileStoreRoundTripsAndIsReadableOnlyByTheUser() throws Exception {
        Path file = tmp.resolve("config/broker.properties");
        BrokerSettingsStore.file(file).save(new BrokerSettings("robot.local:1381", "ide/bob", "t=1 #x"));
        assertThat(BrokerSettingsStore.file(file).load()).contains(new BrokerSettings("robot.local:1381", "ide/bob", "t=1 #x"));
        if (Files.getFileStore(file).supportsFileAttributeView("posix")) {
            assertThat(Files.getPosixFilePermissions(file)).containsExactlyInAnyOrder(PosixFilePermission.OWNER_READ,
                    PosixFilePermission.OWNER_WRITE);
        }
    }

    @Test
    void nothingSavedYetMeansTheDefaults() {
        assertThat(BrokerSettingsStore.file(tmp.resolve("none.properties")).load()).isEmpty();
        try (MonitorViewModel vm = new MonitorViewModel(Runnable::run, BrokerSettingsStore.file(tmp.resolve("none.properties")))) {
            assertThat(vm.settings().nameProperty().get()).isEqualTo("ide/monitor");
            assertThat(vm.settings().tokenProperty().get()).isEmpty();
        }
    }
}
