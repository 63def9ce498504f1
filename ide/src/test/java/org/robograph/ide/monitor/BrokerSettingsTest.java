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
            assertThat(first.addressProperty().get()).isEqualTo(BrokerSettings.DEFAULTS.address());
            first.addressProperty().set("127.0.0.1:1"); // nothing listens: the connect fails, the settings stay
            first.nameProperty().set("ide/alice");
            first.tokenProperty().set("s3cret");
            first.connectWithSettings();
        }
        try (MonitorViewModel second = new MonitorViewModel(Runnable::run, store)) {
            assertThat(second.addressProperty().get()).isEqualTo("127.0.0.1:1");
            assertThat(second.nameProperty().get()).isEqualTo("ide/alice");
            assertThat(second.tokenProperty().get()).isEqualTo("s3cret");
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
            assertThat(vm.nameProperty().get()).isEqualTo("ide/monitor");
            assertThat(vm.tokenProperty().get()).isEmpty();
        }
    }
}
