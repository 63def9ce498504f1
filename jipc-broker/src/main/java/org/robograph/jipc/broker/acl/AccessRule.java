package org.robograph.jipc.broker.acl;

import org.robograph.jipc.protocol.ClientFrame;

/** Decides whether an authenticated client may send one frame. The stock rule asks its {@link Permissions}. */
@FunctionalInterface
public interface AccessRule {
    /** Checks each op against the principal's permissions; {@code reply}, {@code catalog}, {@code ping} always pass. */
    AccessRule BY_PERMISSIONS = (principal, frame) -> {
        Permissions p = principal.permissions();
        if (frame instanceof ClientFrame.Pub pub) {
            return p.mayPublish(pub.type(), pub.to());
        } else if (frame instanceof ClientFrame.Query q) {
            return p.mayQuery(q.type(), q.to());
        } else if (frame instanceof ClientFrame.Sub s) {
            return p.maySubscribe(s.type());
        } else if (frame instanceof ClientFrame.Define d) {
            return p.mayDefine(d.type());
        }
        return true;
    };

    boolean permits(Principal principal, ClientFrame frame);
}
