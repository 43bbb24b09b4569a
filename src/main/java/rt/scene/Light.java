package rt.scene;

import rt.math.Vec3;

/** A white light of intensity I in [0, 1]. */
public sealed interface Light {
    double intensity();

    /** {@code pl i I}: a point light at p_i, with no fall-off. */
    record Point(Vec3 position, double intensity) implements Light {}

    /** {@code dl i I}: light travelling along the unit vector {@code direction}. */
    record Directional(Vec3 direction, double intensity) implements Light {}
}
