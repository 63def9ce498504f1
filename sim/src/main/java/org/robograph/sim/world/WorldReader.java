package org.robograph.sim.world;

import com.fasterxml.jackson.core.JacksonException;
import com.fasterxml.jackson.core.JsonLocation;
import com.fasterxml.jackson.core.JsonParser;
import com.fasterxml.jackson.databind.BeanDescription;
import com.fasterxml.jackson.databind.DeserializationConfig;
import com.fasterxml.jackson.databind.DeserializationContext;
import com.fasterxml.jackson.databind.DeserializationFeature;
import com.fasterxml.jackson.databind.JsonDeserializer;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.deser.BeanDeserializerModifier;
import com.fasterxml.jackson.databind.deser.std.DelegatingDeserializer;
import com.fasterxml.jackson.databind.exc.UnrecognizedPropertyException;
import com.fasterxml.jackson.databind.module.SimpleModule;
import com.fasterxml.jackson.dataformat.yaml.YAMLFactory;
import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Locale;
import java.util.Set;

/**
 * Reads a world from YAML. Coordinates are {@code [x, y]} in metres, headings in degrees, times
 * in seconds. Unknown keys are refused; every error names the line.
 * <pre>
 * name: office
 * size: [20, 12]                      # bounds (0,0)..(20,12)
 * walls:
 *   - segment: [[0, 5], [20, 5]]
 *   - rect: [[0, 0], [20, 12]]        # four walls between two corners
 * doors:
 *   - {name: d1, at: [3, 5], width: 0.7}   # cut out of the wall it lies on
 * points:
 *   - {name: dock, kind: dock, at: [1, 6], heading: 0}   # kind: point | stand | patrol | dock
 * people:
 *   - name: alice
 *     radius: 0.25
 *     loop: true
 *     path: [{t: 0, at: [2, 6]}, {t: 10, at: [18, 6]}]
 * intruders: [...]                    # same as people
 * </pre>
 */
public final class WorldReader {
    /** How close to a wall a door's centre must be to cut it, m. */
    static final double DOOR_TOLERANCE = 0.01;

    private final ObjectMapper mapper;

    public WorldReader() {
        SimpleModule module = new SimpleModule("located");
        module.setDeserializerModifier(new BeanDeserializerModifier() {
            @Override
            public JsonDeserializer<?> modifyDeserializer(DeserializationConfig config, BeanDescription desc,
                                                          JsonDeserializer<?> deserializer) {
                return Located.class.isAssignableFrom(desc.getBeanClass()) ? new LocatingDeserializer(deserializer) : deserializer;
            }
        });
        mapper = new ObjectMapper(new YAMLFactory())
                .registerModule(module)
                .enable(DeserializationFeature.FAIL_ON_UNKNOWN_PROPERTIES)
                .enable(DeserializationFeature.FAIL_ON_NULL_FOR_PRIMITIVES)
                .enable(DeserializationFeature.FAIL_ON_MISSING_CREATOR_PROPERTIES);
    }

    public World read(Path file) throws WorldFormatException, IOException {
        try (InputStream in = Files.newInputStream(file)) {
            return read(in, file.toString());
        }
    }

    /** Reads a world shipped as a class-path resource, e.g. {@code worlds/office.yaml}. */
    public World readResource(String resource) throws WorldFormatException, IOException {
        try (InputStream in = WorldReader.class.getClassLoader().getResourceAsStream(resource)) {
            if (in == null) {
                throw new IOException("no world resource '" + resource + "' on the class path");
            }
            return read(in, resource);
        }
    }

    public World readString(String yaml, String source) throws WorldFormatException {
        try {
            return read(new java.io.ByteArrayInputStream(yaml.getBytes(java.nio.charset.StandardCharsets.UTF_8)), source);
        } catch (IOException e) {
            throw new WorldFormatException(source, 0, e.getMessage(), e);
        }
    }

    public World read(InputStream in, String source) throws WorldFormatException, IOException {
        WorldFile f;
        try {
            f = mapper.readValue(in, WorldFile.class);
        } catch (UnrecognizedPropertyException e) {
            throw new WorldFormatException(source, line(e.getLocation()), "unknown key '" + e.getPropertyName()
                    + "' in " + simpleName(e.getReferringClass()) + " (allowed: " + e.getKnownPropertyIds() + ")", e);
        } catch (JacksonException e) {
            throw new WorldFormatException(source, line(e.getLocation()), e.getOriginalMessage(), e);
        }
        if (f == null) {
            throw new WorldFormatException(source, 0, "empty world file");
        }
        return new Builder(source).build(f);
    }

    private static int line(JsonLocation loc) {
        return loc == null ? 0 : loc.getLineNr();
    }

    private static String simpleName(Class<?> c) {
        if (c == null) {
            return "world";
        }
        return switch (c.getSimpleName()) {
            case "WorldFile" -> "the world";
            case "WallFile" -> "a wall";
            case "DoorFile" -> "a door";
            case "PointFile" -> "a point";
            case "ActorFile" -> "a person";
            case "WaypointFile" -> "a waypoint";
            default -> c.getSimpleName();
        };
    }

    /** Turns the file's adapter objects into the model, checking what Jackson cannot. */
    private static final class Builder {
        private final String source;
        private final Set<String> names = new HashSet<>();

        Builder(String source) {
            this.source = source;
        }

        World build(WorldFile f) throws WorldFormatException {
            require(f.name != null && !f.name.isBlank(), f, "the world needs a 'name'");
            Vec2 size = vec(f.size, f, "size");
            require(size.x() > 0 && size.y() > 0, f, "size must be positive, got " + size);
            List<Segment> walls = new ArrayList<>();
            for (WallFile w : f.walls) {
                require((w.segment == null) != (w.rect == null), w, "a wall is either 'segment' or 'rect'");
                double[][] pts = w.segment != null ? w.segment : w.rect;
                require(pts.length == 2, w, "a wall needs two points, got " + pts.length);
                Vec2 a = vec(pts[0], w, "wall point");
                Vec2 b = vec(pts[1], w, "wall point");
                inBounds(a, size, w, "wall point");
                inBounds(b, size, w, "wall point");
                if (w.segment != null) {
                    require(a.distanceTo(b) > 0, w, "wall segment has zero length");
                    walls.add(new Segment(a, b));
                } else {
                    require(a.x() != b.x() && a.y() != b.y(), w, "rect corners must differ in x and y");
                    Vec2 c = new Vec2(b.x(), a.y());
                    Vec2 d = new Vec2(a.x(), b.y());
                    walls.add(new Segment(a, c));
                    walls.add(new Segment(c, b));
                    walls.add(new Segment(b, d));
                    walls.add(new Segment(d, a));
                }
            }
            List<Door> doors = new ArrayList<>();
            for (DoorFile d : f.doors) {
                unique(d.name, d, "door");
                Vec2 at = vec(d.at, d, "door 'at'");
                require(d.width > 0, d, "door '" + d.name + "' width must be positive, got " + d.width);
                doors.add(cut(walls, d, at));
            }
            List<NamedPoint> points = new ArrayList<>();
            for (PointFile p : f.points) {
                unique(p.name, p, "point");
                Vec2 at = vec(p.at, p, "point 'at'");
                inBounds(at, size, p, "point '" + p.name + "'");
                NamedPoint.Kind kind;
                try {
                    kind = NamedPoint.Kind.valueOf(p.kind.toUpperCase(Locale.ROOT));
                } catch (IllegalArgumentException e) {
                    throw error(p, "point '" + p.name + "' has unknown kind '" + p.kind + "' (point, stand, patrol, dock)");
                }
                points.add(new NamedPoint(p.name, kind, at, Math.toRadians(p.heading)));
            }
            List<ScriptedActor> actors = new ArrayList<>();
            for (ActorFile a : f.people) {
                actors.add(actor(a, ScriptedActor.Kind.PERSON, size));
            }
            for (ActorFile a : f.intruders) {
                actors.add(actor(a, ScriptedActor.Kind.INTRUDER, size));
            }
            return new World(f.name, size.x(), size.y(), walls, doors, points, actors);
        }

        private Door cut(List<Segment> walls, DoorFile d, Vec2 at) throws WorldFormatException {
            for (int i = 0; i < walls.size(); i++) {
                Segment s = walls.get(i);
                if (s.distanceTo(at) <= DOOR_TOLERANCE) {
                    Vec2 dir = s.to().minus(s.from()).unit();
                    double along = at.minus(s.from()).dot(dir);
                    double half = d.width / 2;
                    require(along - half >= -1e-9 && along + half <= s.length() + 1e-9, d,
                            "door '" + d.name + "' (" + d.width + " m) does not fit in its wall " + s.from() + "-" + s.to());
                    walls.remove(i);
                    Vec2 p1 = s.from().plus(dir.times(along - half));
                    Vec2 p2 = s.from().plus(dir.times(along + half));
                    if (p2.distanceTo(s.to()) > 1e-9) {
                        walls.add(i, new Segment(p2, s.to()));
                    }
                    if (p1.distanceTo(s.from()) > 1e-9) {
                        walls.add(i, new Segment(s.from(), p1));
                    }
                    return new Door(d.name, at, d.width, dir);
                }
            }
            throw error(d, "door '" + d.name + "' at " + at + " lies on no wall");
        }

        private ScriptedActor actor(ActorFile a, ScriptedActor.Kind kind, Vec2 size) throws WorldFormatException {
            String what = kind == ScriptedActor.Kind.PERSON ? "person" : "intruder";
            unique(a.name, a, what);
            require(a.radius > 0, a, what + " '" + a.name + "' radius must be positive, got " + a.radius);
            require(!a.path.isEmpty(), a, what + " '" + a.name + "' needs a 'path' with at least one waypoint");
            List<ScriptedActor.Waypoint> path = new ArrayList<>();
            double last = -1;
            for (WaypointFile w : a.path) {
                require(w.t >= 0, w, what + " '" + a.name + "': waypoint time must not be negative, got " + w.t);
                require(w.t > last, w, what + " '" + a.name + "': waypoint time " + w.t + " s is not after the previous one (" + last + " s)");
                Vec2 at = vec(w.at, w, "waypoint 'at'");
                inBounds(at, size, w, "waypoint of '" + a.name + "'");
                path.add(new ScriptedActor.Waypoint(w.t, at));
                last = w.t;
            }
            return new ScriptedActor(a.name, kind, a.radius, a.loop, path);
        }

        private void unique(String name, Located where, String what) throws WorldFormatException {
            require(name != null && !name.isBlank(), where, "a " + what + " needs a 'name'");
            require(names.add(name), where, "duplicate name '" + name + "'");
        }

        private Vec2 vec(double[] v, Located where, String what) throws WorldFormatException {
            require(v != null, where, what + " is missing");
            require(v.length == 2, where, what + " must be [x, y], got " + v.length + " numbers");
            return new Vec2(v[0], v[1]);
        }

        private void inBounds(Vec2 p, Vec2 size, Located where, String what) throws WorldFormatException {
            require(p.x() >= 0 && p.y() >= 0 && p.x() <= size.x() && p.y() <= size.y(), where,
                    what + " " + p + " is outside the world (0, 0)-" + size);
        }

        private void require(boolean ok, Located where, String message) throws WorldFormatException {
            if (!ok) {
                throw error(where, message);
            }
        }

        private WorldFormatException error(Located where, String message) {
            return new WorldFormatException(source, where.line, message);
        }
    }

    /** Adapter objects remember the line they started on. */
    abstract static class Located {
        int line;
    }

    static final class WorldFile extends Located {
        public String name;
        public double[] size;
        public List<WallFile> walls = List.of();
        public List<DoorFile> doors = List.of();
        public List<PointFile> points = List.of();
        public List<ActorFile> people = List.of();
        public List<ActorFile> intruders = List.of();
    }

    static final class WallFile extends Located {
        public double[][] segment;
        public double[][] rect;
    }

    static final class DoorFile extends Located {
        public String name;
        public double[] at;
        public double width;
    }

    static final class PointFile extends Located {
        public String name;
        public String kind = "point";
        public double[] at;
        public double heading;
    }

    static final class ActorFile extends Located {
        public String name;
        public double radius = 0.25;
        public boolean loop;
        public List<WaypointFile> path = List.of();
    }

    static final class WaypointFile extends Located {
        public double t;
        public double[] at;
    }

    private static final class LocatingDeserializer extends DelegatingDeserializer {
        LocatingDeserializer(JsonDeserializer<?> delegate) {
            super(delegate);
        }

        @Override
        protected JsonDeserializer<?> newDelegatingInstance(JsonDeserializer<?> newDelegatee) {
            return new LocatingDeserializer(newDelegatee);
        }

        @Override
        public Object deserialize(JsonParser p, DeserializationContext ctxt) throws IOException {
            int line = p.currentTokenLocation().getLineNr();
            Object o = super.deserialize(p, ctxt);
            if (o instanceof Located l) {
                l.line = line;
            }
            return o;
        }
    }
}
