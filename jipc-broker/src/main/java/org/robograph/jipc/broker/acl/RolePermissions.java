package org.robograph.jipc.broker.acl;

import org.robograph.jipc.protocol.NamePattern;
import org.robograph.jipc.protocol.TypePattern;

import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.concurrent.ConcurrentHashMap;

/** The union of a user's roles, with {@code ${name}}/{@code ${root}} bound to the connected name. */
final class RolePermissions implements Permissions {
    private record Send(TypePattern type, NamePattern to) {
    }

    private record Receive(TypePattern type, NamePattern from, boolean addressed) {
    }

    private final List<Send> publish = new ArrayList<>();
    private final List<Send> query = new ArrayList<>();
    private final List<Receive> subscribe = new ArrayList<>();
    private final List<TypePattern> define = new ArrayList<>();
    private final ConcurrentHashMap<String, Boolean> receiveCache = new ConcurrentHashMap<>();
    private final List<String> roleNames = new ArrayList<>();

    RolePermissions(String name, List<AclPolicy.Role> roles) {
        int slash = name.indexOf('/');
        String root = slash < 0 ? name : name.substring(0, slash);
        for (AclPolicy.Role r : roles) {
            r.publish().forEach(s -> publish.add(send(s, name, root)));
            r.query().forEach(s -> query.add(send(s, name, root)));
            r.subscribe().forEach(s -> subscribe.add(new Receive(TypePattern.parse(s.type()),
                    s.from() == null ? null : NamePattern.parse(AclPolicy.bind(s.from(), name, root)),
                    Boolean.TRUE.equals(s.addressed()))));
            define.addAll(r.define());
            roleNames.add(r.name());
        }
    }

    @Override
    public List<String> roles() {
        return List.copyOf(roleNames);
    }

    private static Send send(AclPolicy.SendRule s, String name, String root) {
        return new Send(TypePattern.parse(s.type()),
                s.to() == null ? null : NamePattern.parse(AclPolicy.bind(s.to(), name, root)));
    }

    @Override
    public boolean mayPublish(String type, Optional<NamePattern> to) {
        return allowed(publish, type, to);
    }

    @Override
    public boolean mayQuery(String type, Optional<NamePattern> to) {
        return allowed(query, type, to);
    }

    private static boolean allowed(List<Send> rules, String type, Optional<NamePattern> to) {
        for (Send s : rules) {
            if (s.type().matches(type)) {
                if (s.to() == null) {
                    return true;
                }
                if (to.isPresent() && s.to().covers(to.get())) {
                    return true;
                }
            }
        }
        return false;
    }

    @Override
    public boolean maySubscribe(TypePattern type) {
        for (Receive r : subscribe) {
            if (r.type().overlaps(type)) {
                return true;
            }
        }
        return false;
    }

    @Override
    public boolean mayReceive(String type, String from, boolean addressedToReceiver) {
        if (receiveCache.size() > 4096) {
            receiveCache.clear();
        }
        String key = type + '\u0000' + from + '\u0000' + addressedToReceiver;
        return receiveCache.computeIfAbsent(key, k -> {
            for (Receive r : subscribe) {
                if (r.type().matches(type) && (r.from() == null || r.from().matches(from))
                        && (!r.addressed() || addressedToReceiver)) {
                    return true;
                }
            }
            return false;
        });
    }

    @Override
    public boolean mayDefine(String type) {
        for (TypePattern p : define) {
            if (p.matches(type)) {
                return true;
            }
        }
        return false;
    }
}
