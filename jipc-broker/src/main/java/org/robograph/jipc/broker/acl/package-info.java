/** Access control: YAML users and roles, salted token hashes, and the {@link org.robograph.jipc.broker.acl.AclHandler} pipeline stage. */
package org.robograph.jipc.broker.acl;
