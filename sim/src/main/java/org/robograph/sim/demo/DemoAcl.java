package org.robograph.sim.demo;

import java.io.ByteArrayInputStream;
import java.nio.charset.StandardCharsets;
import java.security.SecureRandom;
import java.util.HexFormat;
import java.util.List;
import org.robograph.jipc.broker.acl.AclException;
import org.robograph.jipc.broker.acl.AclPolicy;
import org.robograph.jipc.broker.acl.TokenHasher;

/**
 * The demo's generated access control: random tokens and an ACL (JIPC.md) with one user per robot
 * ({@code rN/*}, role robot), the fleet ({@code fleet/*}: dispatcher, detector, monitor), an operator
 * ({@code ops/*}) and a viewer ({@code web/*}). The robots share one token because the simulator connects
 * every robot's {@code rN/sim} client with a single token; each robot is still its own ACL user.
 */
public record DemoAcl(String robotToken, String fleetToken, String operatorToken, String viewerToken, String yaml) {

    public static DemoAcl generate(List<String> robots) {
        String robot = token();
        String fleet = token();
        String operator = token();
        String viewer = token();
        StringBuilder y = new StringBuilder("users:\n");
        for (String r : robots) {
            y.append("  - {user: robot-").append(r).append(", name: \"").append(r).append("/*\", token: \"")
                    .append(TokenHasher.hash(robot)).append("\", roles: [robot]}\n");
        }
        y.append("  - {user: fleet, name: \"fleet/*\", token: \"").append(TokenHasher.hash(fleet)).append("\", roles: [fleet]}\n");
        y.append("  - {user: operator, name: \"ops/*\", token: \"").append(TokenHasher.hash(operator))
                .append("\", roles: [viewer, operator]}\n");
        y.append("  - {user: viewer, name: \"web/*\", token: \"").append(TokenHasher.hash(viewer)).append("\", roles: [viewer]}\n");
        y.append("roles:\n");
        y.append("  robot:\n");
        y.append("    publish: [{type: \"*\"}]\n");
        y.append("    subscribe: [{type: \"*\", from: \"${root}/*\"}, {type: \"*\", addressed: true}]\n");
        y.append("    query: [{type: \"*\"}]\n");
        y.append("    define: [\"*\"]\n");
        y.append("  fleet: {publish: [{type: \"*\"}], subscribe: [{type: \"*\"}], query: [{type: \"*\"}], define: [\"*\"]}\n");
        y.append("  viewer:\n");
        y.append("    subscribe: [{type: robot_pose}, {type: Petri_Net_Status}, {type: End_Petri_Net}, {type: intrusion_alarm}]\n");
        y.append("    query: [{type: Petri_Net_Snapshot}]\n");
        y.append("  operator:\n");
        y.append("    publish: [{type: Run_Petri_Net}, {type: Cancel_Petri_Net}]\n");
        y.append("    subscribe: [{type: Petri_Net_Accepted}, {type: Petri_Net_Rejected}]\n");
        return new DemoAcl(robot, fleet, operator, viewer, y.toString());
    }

    public AclPolicy policy() throws AclException {
        return AclPolicy.load(new ByteArrayInputStream(yaml.getBytes(StandardCharsets.UTF_8)), "demo ACL (generated)");
    }

    private static String token() {
        byte[] b = new byte[16];
        new SecureRandom().nextBytes(b);
        return HexFormat.of().formatHex(b);
    }
}
