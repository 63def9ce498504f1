package org.robograph.jipc.broker.acl;

import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.robograph.jipc.protocol.NamePattern;
import org.robograph.jipc.protocol.TypePattern;

import java.io.ByteArrayInputStream;
import java.nio.charset.StandardCharsets;
import java.util.Map;
import java.util.Optional;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

/** The allow/deny matrix of the three example policies of JIPC.md. */
class AclPolicyTest {
    private static AclPolicy policy;
    private static final Map<String, String> TOKENS = Map.of("r1", ExamplePolicies.R1, "r2", ExamplePolicies.R2,
            "fleet", ExamplePolicies.FLEET, "web", ExamplePolicies.VIEWER, "ops", ExamplePolicies.OPERATOR);

    @BeforeAll
    static void load() throws Exception {
        policy = ExamplePolicies.load();
    }

    private static Permissions as(String name) {
        String root = name.substring(0, name.indexOf('/'));
        return policy.authenticate(name, Optional.of(TOKENS.get(root))).orElseThrow().permissions();
    }

    private static Optional<NamePattern> to(String to) {
        return "-".equals(to) ? Optional.empty() : Optional.of(NamePattern.parse(to));
    }

    @ParameterizedTest(name = "{0} publishes {1} to {2}: {3}")
    @CsvSource({
        "r1/nav, robot_pose, -, true",
        "r1/nav, Anything, r2/nav, true",
        "fleet/dispatch, Run_Petri_Net, r1/dispatch, true",
        "fleet/dispatch, Run_Petri_Net, */dispatch, true",
        "fleet/dispatch, Run_Petri_Net, r1/nav, false",
        "fleet/dispatch, Run_Petri_Net, -, false",
        "fleet/dispatch, Run_Petri_Net, *, false",
        "fleet/dispatch, Cancel_Petri_Net, r1/dispatch, false",
        "web/viewer, Run_Petri_Net, r1/dispatch, false",
        "web/viewer, robot_pose, -, false",
        "ops/alice, Run_Petri_Net, r1/dispatch, true",
        "ops/alice, Cancel_Petri_Net, -, true",
        "ops/alice, robot_pose, -, false",
    })
    void publishMatrix(String name, String type, String to, boolean allowed) {
        assertThat(as(name).mayPublish(type, to(to))).isEqualTo(allowed);
    }

    @ParameterizedTest(name = "{0} receives {1} from {2} (addressed {3}): {4}")
    @CsvSource({
        "r1/dispatch, Done, r1/nav, false, true",
        "r1/dispatch, Done, r2/nav, false, false",
        "r1/dispatch, Run_Petri_Net, fleet/dispatch, true, true",
        "r1/dispatch, Run_Petri_Net, fleet/dispatch, false, false",
        "r2/nav, robot_pose, r2/base, false, true",
        "web/viewer, robot_pose, r1/nav, false, true",
        "web/viewer, Petri_Net_Status, r1/dispatch, false, true",
        "web/viewer, End_Petri_Net, r1/dispatch, false, true",
        "web/viewer, Run_Petri_Net, ops/alice, false, false",
        "web/viewer, secret_map, r1/nav, true, false",
        "ops/alice, robot_pose, r1/nav, false, true",
        "fleet/dispatch, Anything, r7/x, false, true",
    })
    void receiveMatrix(String name, String type, String from, boolean addressed, boolean allowed) {
        assertThat(as(name).mayReceive(type, from, addressed)).isEqualTo(allowed);
    }

    @ParameterizedTest(name = "{0} subscribes {1}: {2}")
    @CsvSource({
        "web/viewer, robot_pose, true",
        "web/viewer, Petri_*, true",
        "web/viewer, Run_Petri_Net, false",
        "r1/nav, *, true",
    })
    void subscribeMatrix(String name, String type, boolean allowed) {
        assertThat(as(name).maySubscribe(TypePattern.parse(type))).isEqualTo(allowed);
    }

    @Test
    void defineIsDeniedUnlessGranted() {
        assertThat(as("r1/nav").mayDefine("robot_pose")).isTrue();
        assertThat(as("web/viewer").mayDefine("robot_pose")).isFalse();
    }

    @Test
    void wrongTokenOrForeignNameIsRefused() {
        assertThat(policy.authenticate("r1/nav", Optional.of("guess"))).isEmpty();
        assertThat(policy.authenticate("r1/nav", Optional.empty())).isEmpty();
        assertThat(policy.authenticate("r2/nav", Optional.of(ExamplePolicies.R1))).isEmpty();
        assertThat(policy.authenticate("intruder", Optional.of(ExamplePolicies.R1))).isEmpty();
        assertThat(policy.authenticate("r1/nav", Optional.of(ExamplePolicies.R1))).isPresent();
    }

    @Test
    void tokensAreStoredSaltedAndVerified() {
        String a = TokenHasher.hash("t", 1000);
        String b = TokenHasher.hash("t", 1000);
        assertThat(a).isNotEqualTo(b).doesNotContain("$t$").startsWith("pbkdf2-sha256$1000$");
        assertThat(TokenHasher.verify("t", a)).isTrue();
        assertThat(TokenHasher.verify("u", a)).isFalse();
        assertThat(TokenHasher.verify("t", "garbage")).isFalse();
    }

    @Test
    void unknownRoleIsAnErrorNamingIt() {
        String yaml = "users:\n  - {name: a, token: \"" + TokenHasher.hash("x", 1000) + "\", roles: [ghost]}\n";
        assertThatThrownBy(() -> AclPolicy.load(new ByteArrayInputStream(yaml.getBytes(StandardCharsets.UTF_8)), "f.yaml"))
                .isInstanceOf(AclException.class).hasMessageContaining("f.yaml").hasMessageContaining("ghost");
    }

    @Test
    void plainTokenInFileIsRejected() {
        String yaml = "users:\n  - {name: a, token: hunter2, roles: []}\n";
        assertThatThrownBy(() -> AclPolicy.load(new ByteArrayInputStream(yaml.getBytes(StandardCharsets.UTF_8)), "f.yaml"))
                .isInstanceOf(AclException.class).hasMessageContaining("hash-token");
    }
}
