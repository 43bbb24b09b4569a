package rt.scene;

import rt.math.Affine;

/**
 * {@code io name}: a copy of a model's group with the CMT current at the {@code io} line;
 * each surface of the copy is rendered with transform·(its own CMT). {@code planes} false:
 * the copy places the model's spheres and triangles but none of its planes, which would have
 * taken its model past the limit on copied planes (the reader says so at the line).
 */
public record Instance(String name, Group model, Affine transform, int line, boolean planes) {
    /** A copy of all of the model. */
    public Instance(String name, Group model, Affine transform, int line) { this(name, model, transform, line, true); }
}
