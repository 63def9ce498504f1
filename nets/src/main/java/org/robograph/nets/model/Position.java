package org.robograph.nets.model;

/** An editor position (or an arc bend point), in canvas units. */
public record Position(double x, double y) {
}
