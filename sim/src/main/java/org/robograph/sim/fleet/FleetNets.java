package org.robograph.sim.fleet;

import java.util.Optional;
import java.util.Set;
import org.robograph.dispatch.LibraryNetSource;
import org.robograph.dispatch.NetSource;
import org.robograph.nets.library.NetLibrary;
import org.robograph.nets.model.PetriNet;

/**
 * The robot-level nets the fleet sends, all in the built-in library ({@code nets/library}): INVESTIGATE
 * (go to an alarm, warn, report {@code investigation_done}) and DOCK (go to the dock, charge), both driving
 * with GO_POINT_GOAL (GO_POINT whose {@code path} transition checks that the plan answers its own goal: a
 * task that preempts another would otherwise take the plan of the preempted task's last {@code set_goal}
 * for its own); TOUR (SHOW_POINT for each stand of a list, the guide robot) and the fleet-level
 * GUIDED_TOUR that sends it to a robot. SURVEILLANCE is generated per fleet ({@link SurveillanceNet}).
 */
public final class FleetNets {
    /** The library nets the fleet scenarios use. */
    public static final Set<String> NAMES = Set.of("INVESTIGATE", "DOCK", "GO_POINT_GOAL", "TOUR", "GUIDED_TOUR");

    private FleetNets() {
    }

    /** One of {@link #NAMES} from the built-in library. */
    public static Optional<PetriNet> find(String name) {
        return NAMES.contains(name) ? NetLibrary.builtIn().find(name) : Optional.empty();
    }

    /** The built-in library, where the fleet's nets live with GO_POINT, SHOW_POINT and PATROL. */
    public static NetSource withLibrary() {
        return new LibraryNetSource(NetLibrary.builtIn());
    }
}
