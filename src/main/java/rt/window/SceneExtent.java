package rt.window;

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

    /** Empty when the scene has no sphere or triangle. */
    public static Optional<SceneExtent> of(Scene scene) {
        Walker w = new Walker(scene.vertices());
        w.add(scene.root(), Affine.IDENTITY);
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

        Walker(Vertices v) { this.v = v; }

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
