package rt.scene;

import rt.math.Vec3;

/**
 * A surface's material as it was current when the surface was read: ambient k_a, diffuse
 * k_d, specular k_s colours (each channel in [0, 1]) and the Blinn-Phong exponent p, with
 * the input lines of the {@code am}, {@code dm} and {@code sm} that set them (0: the initial
 * value, set by no line). A material is made per {@code am}/{@code dm}/{@code sm} line and
 * shared by the surfaces that follow, so its lines cost nothing per surface.
 */
public record Material(Vec3 ambient, Vec3 diffuse, Vec3 specular, double exponent,
        int ambientLine, int diffuseLine, int specularLine) {
    /** The spec's initial material: k_a = 0.2, k_d = 1, k_s = 1, p = 64. */
    public static final Material DEFAULT = new Material(
            new Vec3(0.2, 0.2, 0.2), new Vec3(1, 1, 1), new Vec3(1, 1, 1), 64);

    /** A material set by no line of the input. */
    public Material(Vec3 ambient, Vec3 diffuse, Vec3 specular, double exponent) {
        this(ambient, diffuse, specular, exponent, 0, 0, 0);
    }

    /** {@code am} at {@code line}. */
    public Material withAmbient(Vec3 c, int line) {
        return new Material(c, diffuse, specular, exponent, line, diffuseLine, specularLine);
    }

    /** {@code dm} at {@code line}. */
    public Material withDiffuse(Vec3 c, int line) {
        return new Material(ambient, c, specular, exponent, ambientLine, line, specularLine);
    }

    /** {@code sm} at {@code line}. */
    public Material withSpecular(Vec3 c, double p, int line) {
        return new Material(ambient, diffuse, c, p, ambientLine, diffuseLine, line);
    }

    /** The same values as if set by no line: for comparing what surfaces look like, not where it was said. */
    public Material withoutLines() { return new Material(ambient, diffuse, specular, exponent); }
}
