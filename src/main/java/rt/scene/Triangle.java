package rt.scene;

import rt.math.Affine;

/** {@code ts i j k}: corners p_i, p_j, p_k with corner normals d_i, d_j, d_k. */
public record Triangle(int a, int b, int c, Affine transform, Material material, int line) implements Surface {}
