package rt.scene;

import rt.math.Affine;

/**
 * One sphere or plane line of the input, resolved: vertex index known to be valid, the
 * material and the composite model transform (CMT) current when it was read, and its line
 * number. (Triangles are kept apart, in flat arrays: {@link Triangles}.)
 */
public sealed interface Surface permits Sphere, Plane {
    Affine transform();

    Material material();

    /** The 1-based line of the input that defined this surface. */
    int line();
}
