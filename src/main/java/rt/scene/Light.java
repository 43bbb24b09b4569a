package rt.scene;

import rt.math.Vec3;

/** A white light of intensity I in [0, 1], with the input line that defined it (0: none). */
public sealed interface Light {
    double intensity();

    /** The 1-based line of the input that defined this light, or 0 for a light made in code. */
    int line();

    /** {@code pl i I}: a point light at p_i, with no fall-off. */
    record Point(Vec3 position, double intensity, int line) implements Light {
        public Point(Vec3 position, double intensity) { this(position, intensity, 0); }
    }

    /** {@code dl i I}: light travelling along the unit vector {@code direction}. */
    record Directional(Vec3 direction, double intensity, int line) implements Light {
        public Directional(Vec3 direction, double intensity) { this(direction, intensity, 0); }
    }
}
