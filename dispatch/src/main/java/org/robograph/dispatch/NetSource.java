package org.robograph.dispatch;

import java.util.Map;
import java.util.Optional;
import org.robograph.nets.model.PetriNet;

/** Where a dispatcher finds nets by name (a net library, a map in tests). Asked on every run request. */
@FunctionalInterface
public interface NetSource {
    Optional<PetriNet> find(String name);

    static NetSource of(Map<String, PetriNet> nets) {
        return name -> Optional.ofNullable(nets.get(name));
    }

    static NetSource of(PetriNet... nets) {
        return name -> java.util.Arrays.stream(nets).filter(n -> n.name().equals(name)).findFirst();
    }

    /** This source, then {@code other} for names this one does not know. */
    default NetSource orElse(NetSource other) {
        return name -> find(name).or(() -> other.find(name));
    }
}
