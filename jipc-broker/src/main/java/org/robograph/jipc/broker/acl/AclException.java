package org.robograph.jipc.broker.acl;

/** An ACL file that cannot be used: names the file and what is wrong in it. */
public final class AclException extends Exception {
    public AclException(String message, Throwable cause) {
        super(message, cause);
    }

    public AclException(String message) {
        super(message);
    }
}
