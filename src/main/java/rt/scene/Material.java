package rt.scene;

import rt.math.Vec3;

/**
 * A surface's material as it was current when the surface was read: ambient k_a, diffuse
 * k_d, specular k_s colours (each channel in [0, 1]) and the Blinn-Phong exponent p.
 */
public record Material(Vec3 ambient, Vec3 diffuse, Vec3 specular, double exponent) {
    /** The spec's initial material: k_a = 0.2, k_d = 1, k_s = 1, p = 64. */
    public static final Material DEFAULT = new Material(
            new Vec3(0.2, 0.2, 0.2), new Vec3(1, 1, 1), new Vec3(1, 1, 1), 64);

    public Material withAmbient(Vec3 c) { return new Material(c, diffuse, specular, exponent); }
    public Material withDiffuse(Vec3 c) { return new Material(ambient, c, specular, exponent); }
    public Material withSpecular(Vec3 c, double p) { return new Material(ambient, diffuse, c, p); }
}
