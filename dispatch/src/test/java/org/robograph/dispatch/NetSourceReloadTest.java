package org.robograph.dispatch;

import static org.assertj.core.api.Assertions.assertThat;
import static org.robograph.dispatch.TestRig.map;

import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.FileTime;
import java.time.Instant;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Sub-nets by name from folders then the built-in library; a changed file is used by the next run. */
class NetSourceReloadTest {
    @TempDir
    Path dir;

    private static String net(String say) {
        return """
                <?xml version="1.0" encoding="UTF-8"?>
                <net xmlns="urn:robograph:net:1" name="HELLO">
                  <places>
                    <place id="p" name="P" marked="true"><publish type="say"><field name="text">'%s'</field></publish></place>
                  </places>
                </net>
                """.formatted(say);
    }

    @Test
    void changedNetFileIsPickedUpForTheNextRun() throws Exception {
        Path file = dir.resolve("hello.net.xml");
        Files.writeString(file, net("one"));
        Files.setLastModifiedTime(file, FileTime.from(Instant.now().minusSeconds(60)));
        LibraryNetSource source = LibraryNetSource.of(List.of(dir));
        TestRig rig = new TestRig();
        Dispatcher d = new Dispatcher(Dispatcher.Config.named("r2/dispatch"), rig.bus.client("r2/dispatch"), rig.clock,
                rig.scheduler, rig.loop, source);
        rig.bus.client("r2/ops").publish(Dispatcher.RUN, map("net", "HELLO", "id", "a"), java.util.Optional.of("r2/dispatch"));
        Files.writeString(file, net("two"));
        rig.bus.client("r2/ops").publish(Dispatcher.RUN, map("net", "HELLO", "id", "b"), java.util.Optional.of("r2/dispatch"));
        rig.bus.client("r2/ops").publish(Dispatcher.RUN, map("net", "GO_POINT", "id", "c", "args", map("x", 1, "y", 1)),
                java.util.Optional.of("r2/dispatch"));
        assertThat(rig.ofType("say").stream().map(m -> m.data().get("text"))).containsExactly("one", "two");
        assertThat(rig.ofType("set_goal")).hasSize(1);
        assertThat(d.snapshotNow().nets()).hasSize(3);
    }
}
