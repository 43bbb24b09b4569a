package rt.parse;

import java.util.ArrayList;
import java.util.IdentityHashMap;
import java.util.List;
import java.util.Map;
import rt.math.Affine;
import rt.math.Vec3;
import rt.parse.SceneReader.ModelDefinition;
import rt.parse.SceneReader.TriangleLines;
import rt.scene.IntChunks;
import rt.scene.IntRuns;
import rt.scene.Camera;
import rt.scene.Group;
import rt.scene.Instance;
import rt.scene.Light;
import rt.scene.Material;
import rt.scene.Plane;
import rt.scene.Scene;
import rt.scene.Settings;
import rt.scene.Sphere;
import rt.scene.Surface;
import rt.scene.Triangles;
import rt.scene.Vertices;

/**
 * The second half of reading, after the last line: resolves vertex indices (which may point
 * forward), model names (which may be instanced before they are defined) and the camera,
 * leaving out — with a message at the line that caused it — whatever cannot be rendered.
 */
final class SceneResolver {
    record LightRef(int vertex, double intensity, boolean directional, int line) {}

    record CameraRef(int vertex, int line) {}

    /** An {@code io} by name, or the one copy a visible model places of itself (by definition). */
    record InstanceRef(String name, ModelDefinition definition, Affine transform, int line) {}

    private final Diagnostics diagnostics;
    private final Vertices vertices;
    private final List<Material> materials;
    private final ModelDefinition topLevel;
    private final List<ModelDefinition> allModels;
    private final Map<String, ModelDefinition> models;
    private final List<LightRef> lightRefs;
    private final List<CameraRef> cameraRefs;
    private final Settings settings;

    /**
     * Hostile-input bounds. Models nest at most this deep, so that resolving them and a
     * ray's way down through nested levels cannot overflow a stack. Copies of spheres and
     * meshes have no bound: a model instanced inside another is kept as it is (the
     * renderer's levels), so 24 models each placing ten of the one before cost 24 models,
     * not 10²⁴ copies; resolving is bounded by the input's size, each model resolved once.
     */
    static final int MAX_NESTING = 1000;

    /** A resolved model: its group, how deep instances nest in it, and how many planes it places (at most the limit). */
    private record Built(Group group, int height, long planes) {}

    private final Map<ModelDefinition, Built> built = new IdentityHashMap<>();
    private final Map<ModelDefinition, Boolean> building = new IdentityHashMap<>();

    SceneResolver(Diagnostics diagnostics, Vertices vertices, List<Material> materials, ModelDefinition topLevel,
            List<ModelDefinition> allModels, Map<String, ModelDefinition> models, List<LightRef> lights,
            List<CameraRef> cameras, Settings settings) {
        this.diagnostics = diagnostics;
        this.vertices = vertices;
        this.materials = materials;
        this.topLevel = topLevel;
        this.allModels = allModels;
        this.models = models;
        this.lightRefs = lights;
        this.cameraRefs = cameras;
        this.settings = settings;
    }

    Scene resolve() {
        Group root = group(topLevel);
        // Models never placed still get their lines checked, so every bad line is reported.
        for (ModelDefinition m : allModels) group(m);
        return new Scene(vertices, materials, root, lights(), camera(), settings);
    }

    private Group group(ModelDefinition def) {
        return resolved(def).group();
    }

    private Built resolved(ModelDefinition def) {
        Built done = built.get(def);
        if (done != null) return done;
        building.put(def, true);
        List<Surface> surfaces = new ArrayList<>(def.surfaces.size());
        for (Surface s : def.surfaces) if (valid(s)) surfaces.add(s);
        List<Triangles> triangles = new ArrayList<>(def.triangles.size());
        for (TriangleLines t : def.triangles.values()) {
            Triangles valid = valid(t);
            if (valid != null) triangles.add(valid);
        }
        def.triangles.clear(); // the raw lines are no longer needed
        List<Instance> instances = new ArrayList<>();
        long planes = 0;
        for (Surface s : surfaces) if (s instanceof Plane) planes++;
        int height = 0;
        PlanesRefused refused = null;
        for (InstanceRef ref : def.instances) {
            ModelDefinition target = ref.definition() != null ? ref.definition() : models.get(ref.name());
            String name = target != null ? target.name : ref.name();
            if (target == null) {
                diagnostics.error(ref.line(), "io: no model named '" + ref.name() + "' is defined; line ignored");
            } else if (building.containsKey(target)) {
                diagnostics.error(ref.line(), "io: instancing '" + name + "' here makes a cycle (model '" + name
                        + "' would contain itself); line ignored");
            } else if (building.size() > MAX_NESTING) { // checked before recursing: no input can overflow the stack
                tooDeep(ref, name);
            } else {
                Built model = resolved(target);
                if (ref.transform().isSingular()) {
                    diagnostics.warning(ref.line(), "io: the transform of this instance of '" + name
                            + "' is singular (it flattens space); instance left out");
                } else if (model.height() >= MAX_NESTING) {
                    tooDeep(ref, name);
                } else {
                    // each model's count is at most the limit: the sum cannot overflow
                    boolean withPlanes = planes + model.planes() <= Scene.MAX_PLACED_PLANES;
                    if (withPlanes) planes += model.planes();
                    else if (refused == null) refused = new PlanesRefused(ref.line(), name, model.planes());
                    else refused.more.add(ref.line());
                    instances.add(new Instance(name, model.group(), ref.transform(), ref.line(), withPlanes));
                    height = Math.max(height, model.height() + 1);
                }
            }
        }
        if (refused != null) refused.report(diagnostics);
        building.remove(def);
        Built b = new Built(new Group(surfaces, triangles, instances), height, planes);
        built.put(def, b);
        return b;
    }

    /** The io lines of one model placed without their planes: one message, at the first. */
    private static final class PlanesRefused {
        /** Later lines named in the message; more are counted. */
        static final int LINES_NAMED = 5;
        final int line;
        final String name;
        final long planes;
        final List<Integer> more = new ArrayList<>();

        PlanesRefused(int line, String name, long planes) {
            this.line = line;
            this.name = name;
            this.planes = planes;
        }

        void report(Diagnostics diagnostics) {
            StringBuilder text = new StringBuilder("io: this instance of '").append(name).append("' would place ")
                    .append(planes).append(" more planes, over the limit of ").append(Scene.MAX_PLACED_PLANES)
                    .append(" planes in one model or scene (a plane has no bounds, so each copy is tested by every ray);")
                    .append(" it is placed without its planes");
            if (!more.isEmpty()) {
                text.append(", as are the instances of ").append(more.size()).append(" later io line")
                        .append(more.size() == 1 ? "" : "s").append(" that would pass it too (");
                for (int k = 0; k < Math.min(more.size(), LINES_NAMED); k++) text.append(k == 0 ? "" : ", ").append(more.get(k));
                text.append(more.size() > LINES_NAMED ? ", …)" : ")");
            }
            diagnostics.error(line, text.toString());
        }
    }

    private void tooDeep(InstanceRef ref, String name) {
        diagnostics.error(ref.line(), "io: instancing '" + name + "' here nests models more than " + MAX_NESTING
                + " deep; line ignored");
    }

    private boolean indexOk(int index, int line, String type) {
        if (index < vertices.count()) return true;
        diagnostics.error(line, type + ": vertex index " + index + " does not exist (the input has "
                + vertices.count() + " vertices, 0.." + (vertices.count() - 1) + "); left out");
        return false;
    }

    private boolean valid(Surface s) {
        if (s instanceof Sphere sp) {
            if (!indexOk(sp.vertex(), sp.line(), "ss")) return false;
            if (vertices.direction(sp.vertex()).isZero()) {
                diagnostics.warning(sp.line(), "ss: sphere of radius 0 (vertex " + sp.vertex()
                        + " has a zero direction); left out");
                return false;
            }
        } else if (s instanceof Plane pl) {
            if (!indexOk(pl.vertex(), pl.line(), "ps")) return false;
            if (vertices.direction(pl.vertex()).isZero()) {
                diagnostics.warning(pl.line(), "ps: plane normal is zero (vertex " + pl.vertex() + "); left out");
                return false;
            }
        }
        if (s.transform().isSingular()) {
            singular(s.line());
            return false;
        }
        return true;
    }

    private void singular(int line) {
        diagnostics.warning(line, "the transform current at this line is singular (it flattens space); surface left out");
    }

    /**
     * The triangles of {@code t} that can be rendered, in input order, each left-out one
     * reported at its line: a corner that does not exist, zero area, a singular CMT. Null if
     * none is left. The raw sequences are compacted in place and handed on, not copied.
     */
    private Triangles valid(TriangleLines t) {
        IntChunks corners = t.corners;
        boolean singular = t.transform.isSingular();
        Vertices v = vertices;
        int n = t.lines.size(), kept = 0;
        // a big mesh is checked on all cores first; only one with a triangle to leave out (and report) takes the pass below
        if (n >= AllRenderable.GRAIN && !singular
                && java.util.concurrent.ForkJoinPool.commonPool().invoke(new AllRenderable(corners, v, 0, n))) {
            return new Triangles(t.transform, n, corners, t.materials, t.lines);
        }
        IntRuns materials = null, lines = null; // made once a triangle is left out
        for (int i = 0; i < n; i++) {
            int a = corners.get(3 * i), b = corners.get(3 * i + 1), c = corners.get(3 * i + 2), line = t.lines.get(i);
            if (!valid(a, b, c, line, singular, v)) {
                if (materials == null) {
                    materials = new IntRuns(0);
                    lines = new IntRuns(1);
                    for (int k = 0; k < i; k++) {
                        materials.add(t.materials.get(k));
                        lines.add(t.lines.get(k));
                    }
                }
                continue;
            }
            if (materials != null) {
                corners.set(3 * kept, a);
                corners.set(3 * kept + 1, b);
                corners.set(3 * kept + 2, c);
                materials.add(t.materials.get(i));
                lines.add(line);
            }
            kept++;
        }
        if (kept == 0) return null;
        corners.truncate(3 * kept);
        return materials == null ? new Triangles(t.transform, kept, corners, t.materials, t.lines)
                : new Triangles(t.transform, kept, corners, materials, lines);
    }

    /** Whether triangles from..to−1 all pass {@link #valid(int, int, int, int, boolean, Vertices)} under a non-singular CMT. */
    private static final class AllRenderable extends java.util.concurrent.RecursiveTask<Boolean> {
        static final int GRAIN = 1 << 15;
        final IntChunks corners;
        final Vertices v;
        final int from, to;

        AllRenderable(IntChunks corners, Vertices v, int from, int to) {
            this.corners = corners;
            this.v = v;
            this.from = from;
            this.to = to;
        }

        @Override
        protected Boolean compute() {
            if (to - from > GRAIN) {
                int mid = (from + to) >>> 1;
                AllRenderable right = new AllRenderable(corners, v, mid, to);
                right.fork();
                boolean left = new AllRenderable(corners, v, from, mid).compute();
                return right.join() && left;
            }
            int count = v.count();
            for (int i = from; i < to; i++) {
                int a = corners.get(3 * i), b = corners.get(3 * i + 1), c = corners.get(3 * i + 2);
                if (a >= count || b >= count || c >= count || zeroArea(a, b, c, v)) return false;
            }
            return true;
        }
    }

    /** The normal (p_b − p_a) × (p_c − p_a) is exactly zero. */
    private static boolean zeroArea(int a, int b, int c, Vertices v) {
        double ax = v.component(a, 0), ay = v.component(a, 1), az = v.component(a, 2);
        double ex = v.component(b, 0) - ax, ey = v.component(b, 1) - ay, ez = v.component(b, 2) - az;
        double fx = v.component(c, 0) - ax, fy = v.component(c, 1) - ay, fz = v.component(c, 2) - az;
        return ey * fz - ez * fy == 0 && ez * fx - ex * fz == 0 && ex * fy - ey * fx == 0;
    }

    /** Whether triangle a b c can be rendered; if not, says why at its line. */
    private boolean valid(int a, int b, int c, int line, boolean singularTransform, Vertices v) {
        boolean ok = indexOk(a, line, "ts");
        ok &= indexOk(b, line, "ts");
        ok &= indexOk(c, line, "ts");
        if (!ok) return false;
        if (zeroArea(a, b, c, v)) {
            diagnostics.warning(line, "ts: triangle " + a + " " + b + " " + c + " has zero area; left out");
            return false;
        }
        if (singularTransform) {
            singular(line);
            return false;
        }
        return true;
    }

    private List<Light> lights() {
        List<Light> out = new ArrayList<>();
        for (LightRef ref : lightRefs) {
            String type = ref.directional() ? "dl" : "pl";
            if (!indexOk(ref.vertex(), ref.line(), type)) continue;
            if (ref.directional()) {
                Vec3 d = vertices.direction(ref.vertex());
                if (d.isZero()) {
                    diagnostics.warning(ref.line(), "dl: light direction is zero (vertex " + ref.vertex() + "); left out");
                    continue;
                }
                out.add(new Light.Directional(d.normalized(), ref.intensity(), ref.line()));
            } else {
                out.add(new Light.Point(vertices.position(ref.vertex()), ref.intensity(), ref.line()));
            }
        }
        return out;
    }

    private Camera camera() {
        Camera camera = Camera.DEFAULT;
        for (CameraRef ref : cameraRefs) {
            if (!indexOk(ref.vertex(), ref.line(), "cc")) continue;
            Vec3 d = vertices.direction(ref.vertex());
            var c = Camera.looking(vertices.position(ref.vertex()), d);
            if (c.isEmpty()) {
                diagnostics.error(ref.line(), "cc: view direction " + vec(d) + (d.isZero() ? " is zero" : " is vertical")
                        + ", so the camera's right axis d x (0,1,0) is undefined; line ignored");
            } else {
                camera = c.get();
            }
        }
        return camera;
    }

    private static String vec(Vec3 v) {
        return "(" + SceneReader.fmt(v.x()) + ", " + SceneReader.fmt(v.y()) + ", " + SceneReader.fmt(v.z()) + ")";
    }
}
