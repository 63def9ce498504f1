package org.robograph.sim.world;

/** A named gap in a wall, {@code width} metres wide, centred at {@code center}, along {@code direction} (unit, along the wall). */
public record Door(String name, Vec2 center, double width, Vec2 direction) {
}
