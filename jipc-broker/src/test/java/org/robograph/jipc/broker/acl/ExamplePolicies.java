package org.robograph.jipc.broker.acl;

import java.io.ByteArrayInputStream;
import java.nio.charset.StandardCharsets;

/** The three example policies of JIPC.md in one ACL file, with tokens hashed at a low work factor for speed. */
final class ExamplePolicies {
    static final String R1 = "r1-secret";
    static final String R2 = "r2-secret";
    static final String FLEET = "fleet-secret";
    static final String VIEWER = "viewer-secret";
    static final String OPERATOR = "operator-secret";

    private ExamplePolicies() {
    }

    static String yaml() {
        return """
                users:
                  - {user: robot-r1, name: "r1/*", token: "%s", roles: [robot]}
                  - {user: robot-r2, name: "r2/*", token: "%s", roles: [robot]}
                  - {user: fleet, name: fleet/dispatch, token: "%s", roles: [dispatcher]}
                  - {user: viewer, name: "web/*", token: "%s", roles: [viewer]}
                  - {user: operator, name: "ops/*", token: "%s", roles: [viewer, operator]}
                roles:
                  robot:
                    publish: [{type: "*"}]
                    subscribe: [{type: "*", from: "${root}/*"}, {type: "*", addressed: true}]
                    query: [{type: "*"}]
                    define: ["*"]
                  dispatcher:
                    publish: [{type: Run_Petri_Net, to: "*/dispatch"}]
                    subscribe: [{type: "*"}]
                  viewer:
                    subscribe: [{type: Petri_Net_Status}, {type: End_Petri_Net}, {type: robot_pose}]
                  operator:
                    publish: [{type: Run_Petri_Net}, {type: Cancel_Petri_Net}]
                """.formatted(TokenHasher.hash(R1, 1000), TokenHasher.hash(R2, 1000), TokenHasher.hash(FLEET, 1000),
                TokenHasher.hash(VIEWER, 1000), TokenHasher.hash(OPERATOR, 1000));
    }

    static AclPolicy load() throws AclException {
        return AclPolicy.load(new ByteArrayInputStream(yaml().getBytes(StandardCharsets.UTF_8)), "examples.yaml");
    }
}
