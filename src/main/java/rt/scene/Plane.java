package rt.scene;

import rt.math.Affine;

/** {@code ps i}: the plane through p_i with outward normal d_i. */
public record Plane(int vertex, Affine transform, Material material, int line) implements Surface {}
