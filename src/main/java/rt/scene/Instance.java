package rt.scene;

import rt.math.Affine;

/**
 * {@code io name}: a copy of a model's group with the CMT current at the {@code io} line;
 * each surface of the copy is rendered with transform·(its own CMT).
 */
public record Instance(String name, Group model, Affine transform, int line) {}
