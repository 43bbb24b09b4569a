package rt.scene;

import rt.math.Affine;

/** {@code ss i}: centre p_i, radius ‖d_i‖, before the transform (so an ellipsoid after it). */
public record Sphere(int vertex, Affine transform, Material material, int line) implements Surface {}
