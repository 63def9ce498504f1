package org.robograph.sim.world;

/** A named place on the map (a stand, a patrol point, the dock); heading in radians. */
public record NamedPoint(String name, Kind kind, Vec2 position, double heading) {
    /** What a named point is for. */
    public enum Kind { POINT, STAND, PATROL, DOCK }
}
