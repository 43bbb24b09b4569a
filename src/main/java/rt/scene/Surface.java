package rt.scene;

import rt.math.Affine;

/**
 * One surface line of the input, resolved: vertex indices known to be valid, the material
 * and the composite model transform (CMT) current when it was read, and its line number.
 */
public sealed interface Surface permits Sphere, Plane, Triangle {
    Affine transform();

    Material material();

    /** The 1-based line of the input that defined this surface. */
    int line();
}
