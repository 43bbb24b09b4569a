package rt.scene;

import java.util.Optional;
import rt.math.Vec3;

/**
 * The pinhole camera: eye e and the orthonormal frame u (right), v (up), w (backwards).
 * Projection: 60° horizontal field of view, image plane one unit wide at distance √3/2.
 */
public record Camera(Vec3 eye, Vec3 u, Vec3 v, Vec3 w) {
    /** Eye at the origin looking down −z with +y up. */
    public static final Camera DEFAULT = new Camera(Vec3.ZERO, new Vec3(1, 0, 0), new Vec3(0, 1, 0), new Vec3(0, 0, 1));

    /** Distance from the eye to the image plane: (1/2)/tan(30°) = √3/2. */
    public static final double FOCAL_DISTANCE = Math.sqrt(3) / 2;

    /**
     * The spec's {@code cc} camera: w = −d, u ∥ d × (0,1,0), v = w × u. Empty when the view
     * direction is zero or vertical, where u is undefined.
     */
    public static Optional<Camera> looking(Vec3 eye, Vec3 direction) {
        Vec3 u = direction.cross(new Vec3(0, 1, 0));
        if (u.isZero() || !Double.isFinite(u.maxAbs())) return Optional.empty(); // not its length: 1e-200 squares to 0
        Vec3 w = direction.times(-1).normalized();
        Vec3 un = u.normalized();
        return Optional.of(new Camera(eye, un, w.cross(un), w));
    }

    /** The view direction −w. */
    public Vec3 direction() { return w.times(-1); }
}
