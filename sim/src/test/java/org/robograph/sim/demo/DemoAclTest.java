package org.robograph.sim.demo;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import java.util.Optional;
import org.junit.jupiter.api.Test;
import org.robograph.jipc.broker.acl.AclPolicy;

class DemoAclTest {
    private final DemoAcl acl = DemoAcl.generate(List.of("r1", "r2"));

    @Test
    void eachRoleIsAdmittedOnlyUnderItsOwnNames() throws Exception {
        AclPolicy policy = acl.policy();
        assertThat(policy.authenticate("r2/base", Optional.of(acl.robotToken()))).isPresent();
        assertThat(policy.authenticate("fleet/dispatch", Optional.of(acl.fleetToken()))).isPresent();
        assertThat(policy.authenticate("ops/alice", Optional.of(acl.operatorToken()))).isPresent();
        assertThat(policy.authenticate("web/bob", Optional.of(acl.viewerToken()))).isPresent();
        assertThat(policy.authenticate("r3/base", Optional.of(acl.robotToken()))).isEmpty();
        assertThat(policy.authenticate("fleet/dispatch", Optional.of(acl.viewerToken()))).isEmpty();
        assertThat(policy.authenticate("r1/dispatch", Optional.of(acl.operatorToken()))).isEmpty();
    }

    @Test
    void tokensAreFreshAndOnlyTheirHashesAreInTheAcl() {
        DemoAcl other = DemoAcl.generate(List.of("r1", "r2"));
        assertThat(other.operatorToken()).isNotEqualTo(acl.operatorToken()).hasSize(32);
        assertThat(acl.yaml()).doesNotContain(acl.robotToken(), acl.fleetToken(), acl.operatorToken(), acl.viewerToken());
    }
}
