package rt.window;

import java.util.IdentityHashMap;
import java.util.Map;
import java.util.Optional;
import rt.math.Affine;
import rt.math.Vec3;
import rt.scene.Camera;
import rt.scene.Group;
import rt.scene.Instance;
import rt.scene.Scene;
import rt.scene.Sphere;
import rt.scene.Surface;
import rt.scene.Triangles;
import rt.scene.Vertices;

/** The world-space bounding box of a scene's bounded surfaces (spheres and triangles; planes are infinite). */
public record SceneExtent(Vec3 min, Vec3 max) {
    /** One move per key press: this fraction of the viewing distance. */
    static final double STEP_FRACTION = 1.0 / 20;

    public Vec3 centre() { return min.plus(max).times(0.5); }

    public double halfDiagonal() { return max.minus(min).length() / 2; }

    /**
     * Scenes placing at most this many surfaces are measured copy by copy, every corner
     * transformed; bigger ones (models nested deep place 10²⁴) model by model, each model's box
     * in its own space once, an instance's box the bounds of its model's box under the
     * instance's transform: a little larger where instances turn, but found in time bounded by
     * the input.
     */
    static final long EXACT_WALK = 1 << 20;

    /** Empty when the scene has no sphere or triangle. */
    public static Optional<SceneExtent> of(Scene scene) {
        Walker w = new Walker(scene.vertices());
        if (scene.root().placedSurfaceCount() <= EXACT_WALK) w.add(scene.root(), Affine.IDENTITY);
        else w.include(w.box(scene.root()), Affine.IDENTITY);
        if (w.min[0] > w.max[0]) return Optional.empty();
        return Optional.of(new SceneExtent(new Vec3(w.min[0], w.min[1], w.min[2]), new Vec3(w.max[0], w.max[1], w.max[2])));
    }

    /**
     * A twentieth of the viewing distance: the larger of eye-to-centre and the half-diagonal
     * (so a camera inside the scene still gets a step fitted to it); 1 when nothing is bounded.
     */
    public static double defaultStep(Camera camera, Optional<SceneExtent> extent) {
        double distance = extent.map(e -> Math.max(camera.eye().minus(e.centre()).length(), e.halfDiagonal())).orElse(0.0);
        double step = distance * STEP_FRACTION;
        return step > 0 && Double.isFinite(step) ? step : 1;
    }

    private static final class Walker {
        final Vertices v;
        final double[] min = {Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY};
        final double[] max = {Double.NEGATIVE_INFINITY, Double.NEGATIVE_INFINITY, Double.NEGATIVE_INFINITY};

        /** Per model: its box in its own space, min x y z then max x y z (empty: min > max). */
        final Map<Group, double[]> boxes = new IdentityHashMap<>();

        Walker(Vertices v) { this.v = v; }

        /** Model g's box in its own space, made once. */
        double[] box(Group g) {
            double[] known = boxes.get(g);
            if (known != null) return known;
            Walker own = new Walker(v);
            for (Surface s : g.surfaces()) own.add(s, s.transform());
            for (Triangles t : g.triangles()) {
                for (int i = 0; i < 3 * t.count(); i++) own.include(t.transform().applyToPoint(v.position(t.corner(i / 3, i % 3))));
            }
            for (Instance i : g.instances()) own.include(box(i.model()), i.transform());
            double[] box = {own.min[0], own.min[1], own.min[2], own.max[0], own.max[1], own.max[2]};
            boxes.put(g, box);
            return box;
        }

        /** The bounds of box b under m: centre ± Σ_j |m_ij|·half_j (Arvo 1990). */
        void include(double[] b, Affine m) {
            if (b[0] > b[3]) return;
            for (int i = 0; i < 3; i++) {
                double c = m.get(i, 3), e = 0;
                for (int j = 0; j < 3; j++) {
                    c += m.get(i, j) * 0.5 * (b[j] + b[3 + j]);
                    e += Math.abs(m.get(i, j)) * 0.5 * (b[3 + j] - b[j]);
                }
                include(i, c - e);
                include(i, c + e);
            }
        }

        void add(Group g, Affine parent) {
            for (Surface s : g.surfaces()) add(s, parent.times(s.transform()));
            for (Triangles t : g.triangles()) {
                Affine m = parent.times(t.transform());
                for (int i = 0; i < 3 * t.count(); i++) include(m.applyToPoint(v.position(t.corner(i / 3, i % 3))));
            }
            for (Instance i : g.instances()) add(i.model(), parent.times(i.transform()));
        }

        void add(Surface s, Affine m) {
            if (s instanceof Sphere sp) {
                // the ellipsoid m(centre + r·unit ball) reaches r·‖row i of m's linear part‖ along axis i
                Vec3 c = m.applyToPoint(v.position(sp.vertex()));
                double r = v.direction(sp.vertex()).length();
                for (int i = 0; i < 3; i++) {
                    double e = r * Math.sqrt(sq(m.get(i, 0)) + sq(m.get(i, 1)) + sq(m.get(i, 2)));
                    include(i, component(c, i) - e);
                    include(i, component(c, i) + e);
                }
            }
        }

        void include(Vec3 p) {
            for (int i = 0; i < 3; i++) include(i, component(p, i));
        }

        void include(int axis, double value) {
            if (!Double.isFinite(value)) return;
            min[axis] = Math.min(min[axis], value);
            max[axis] = Math.max(max[axis], value);
        }

        static double component(Vec3 p, int i) { return i == 0 ? p.x() : i == 1 ? p.y() : p.z(); }

        static double sq(double x) { return x * x; }
    }
}
