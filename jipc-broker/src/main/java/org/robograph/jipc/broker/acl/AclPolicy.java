package org.robograph.jipc.broker.acl;

import com.fasterxml.jackson.annotation.JsonProperty;
import com.fasterxml.jackson.databind.DeserializationFeature;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.dataformat.yaml.YAMLFactory;
import org.robograph.jipc.protocol.NamePattern;
import org.robograph.jipc.protocol.TypePattern;

import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;

/**
 * The access-control list read from YAML: users (the name pattern they may connect as, a salted token
 * hash, roles) and roles (allowed {@code publish} types with {@code to} patterns, {@code subscribe} types
 * with {@code from} patterns or {@code addressed: true}, {@code query}, {@code define}). Deny is the default.
 * In patterns {@code ${name}} stands for the connecting client's name and {@code ${root}} for its first
 * segment, so one role serves every robot.
 *
 * <pre>
 * users:
 *   - user: r1-modules
 *     name: "r1/*"
 *     token: "pbkdf2-sha256$20000$...$..."
 *     roles: [robot]
 * roles:
 *   robot:
 *     publish:   [{type: "*"}]
 *     subscribe: [{type: "*", from: "${root}/*"}, {type: "*", addressed: true}]
 * </pre>
 */
public final class AclPolicy implements Authenticator {
    private final List<User> users;
    private final Map<String, Role> roles;

    private AclPolicy(List<User> users, Map<String, Role> roles) {
        this.users = users;
        this.roles = roles;
    }

    /** Reads and checks an ACL file. */
    public static AclPolicy load(Path file) throws AclException {
        try (InputStream in = Files.newInputStream(file)) {
            return load(in, file.toString());
        } catch (IOException e) {
            throw new AclException(file + ": " + e.getMessage(), e);
        }
    }

    /** Reads and checks ACL YAML from a stream; {@code source} names it in errors. */
    public static AclPolicy load(InputStream in, String source) throws AclException {
        ObjectMapper yaml = new ObjectMapper(new YAMLFactory())
                .enable(DeserializationFeature.FAIL_ON_UNKNOWN_PROPERTIES);
        AclFile file;
        try {
            file = yaml.readValue(in, AclFile.class);
        } catch (IOException e) {
            throw new AclException(source + ": " + e.getMessage(), e);
        }
        if (file == null) {
            throw new AclException(source + ": empty ACL file");
        }
        Map<String, Role> roles = new LinkedHashMap<>();
        if (file.roles() != null) {
            for (Map.Entry<String, RoleEntry> e : file.roles().entrySet()) {
                roles.put(e.getKey(), Role.from(e.getKey(), e.getValue(), source));
            }
        }
        List<User> users = new ArrayList<>();
        if (file.users() != null) {
            int i = 0;
            for (UserEntry u : file.users()) {
                String where = source + ": users[" + i++ + "]";
                if (u.name() == null || u.token() == null) {
                    throw new AclException(where + ": 'name' and 'token' are required");
                }
                NamePattern pattern;
                try {
                    pattern = NamePattern.parse(u.name());
                } catch (IllegalArgumentException ex) {
                    throw new AclException(where + ": " + ex.getMessage());
                }
                if (!TokenHasher.isWellFormed(u.token())) {
                    throw new AclException(where + ": token must be a hash made by 'broker hash-token'");
                }
                List<Role> userRoles = new ArrayList<>();
                for (String r : u.roles() == null ? List.<String>of() : u.roles()) {
                    Role role = roles.get(r);
                    if (role == null) {
                        throw new AclException(where + ": unknown role '" + r + "'");
                    }
                    userRoles.add(role);
                }
                users.add(new User(u.user() == null ? u.name() : u.user(), pattern, u.token(), List.copyOf(userRoles)));
            }
        }
        return new AclPolicy(List.copyOf(users), Map.copyOf(roles));
    }

    @Override
    public Optional<Principal> authenticate(String name, Optional<String> token) {
        String t = token.orElse("");
        boolean tried = false;
        for (User u : users) {
            if (u.name().matches(name)) {
                tried = true;
                if (token.isPresent() && TokenHasher.verify(t, u.tokenHash())) {
                    return Optional.of(new Principal(name, u.label(), new RolePermissions(name, u.roles())));
                }
            }
        }
        if (!tried) {
            TokenHasher.verifyDummy(t);
        }
        return Optional.empty();
    }

    /** Number of users, for logs. */
    public int userCount() {
        return users.size();
    }

    /** Number of roles, for logs. */
    public int roleCount() {
        return roles.size();
    }

    record AclFile(List<UserEntry> users, Map<String, RoleEntry> roles) {
    }

    record UserEntry(String user, String name, String token, List<String> roles) {
    }

    record RoleEntry(List<SendRule> publish, List<ReceiveRule> subscribe, List<SendRule> query, List<String> define) {
    }

    record SendRule(String type, String to) {
    }

    record ReceiveRule(String type, String from, @JsonProperty("addressed") Boolean addressed) {
    }

    private record User(String label, NamePattern name, String tokenHash, List<Role> roles) {
    }

    /** A role with its patterns still as text: {@code ${name}}/{@code ${root}} are bound per client. */
    record Role(String name, List<SendRule> publish, List<ReceiveRule> subscribe, List<SendRule> query,
                List<TypePattern> define) {
        static Role from(String name, RoleEntry e, String source) throws AclException {
            String where = source + ": roles." + name;
            RoleEntry r = e == null ? new RoleEntry(null, null, null, null) : e;
            List<SendRule> pub = r.publish() == null ? List.of() : List.copyOf(r.publish());
            List<ReceiveRule> sub = r.subscribe() == null ? List.of() : List.copyOf(r.subscribe());
            List<SendRule> query = r.query() == null ? List.of() : List.copyOf(r.query());
            List<TypePattern> define = new ArrayList<>();
            try {
                for (SendRule s : pub) {
                    check(s.type(), s.to(), where + ".publish");
                }
                for (SendRule s : query) {
                    check(s.type(), s.to(), where + ".query");
                }
                for (ReceiveRule s : sub) {
                    check(s.type(), s.from(), where + ".subscribe");
                }
                for (String d : r.define() == null ? List.<String>of() : r.define()) {
                    define.add(TypePattern.parse(d));
                }
            } catch (IllegalArgumentException ex) {
                throw new AclException(where + ": " + ex.getMessage());
            }
            return new Role(name, pub, sub, query, List.copyOf(define));
        }

        private static void check(String type, String pattern, String where) throws AclException {
            if (type == null) {
                throw new AclException(where + ": every rule needs 'type'");
            }
            TypePattern.parse(type);
            if (pattern != null) {
                NamePattern.parse(bind(pattern, "x", "x"));
            }
        }
    }

    static String bind(String pattern, String name, String root) {
        return pattern.replace("${name}", name).replace("${root}", root);
    }
}
