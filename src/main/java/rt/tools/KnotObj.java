package rt.tools;

import java.io.IOException;
import java.io.Writer;

/**
 * A Wavefront OBJ model rt makes itself, so that staging can be shown and tested without a
 * model from elsewhere: a tube round the trefoil knot, the (2, 3) torus knot
 * c(t) = ((R + r cos 3t) cos 2t, (R + r cos 3t) sin 2t, r sin 3t), standing in the x–y plane
 * (y up, as OBJ models usually are). Its cross-section is a circle in the plane normal to the
 * curve, set out along the direction from the torus's core circle to the curve, made normal to
 * the tangent: that direction is periodic in t, so the tube closes on itself without a seam
 * or twist. Each vertex carries the tube's true normal ({@code vn}, written after its {@code v}); faces are quads.
 */
final class KnotObj {
    /** The torus the knot winds round: core radius and tube-centre offset; the tube's own radius. */
    static final double CORE = 2, OFFSET = 0.8, TUBE = 0.35;

    private KnotObj() {}

    /** Writes a knot of about {@code triangles} triangles (at least 6 × 48: rings of 6 round, 24 rings along). */
    static void write(Writer out, int triangles) throws IOException {
        // along : round = 8 : 1, and 2 triangles per quad: along · round · 2 ≈ triangles
        int round = (int) Math.max(6, Math.round(Math.sqrt(triangles / 16.0)));
        int along = Math.max(24, (int) Math.round(triangles / (2.0 * round)));
        StringBuilder b = new StringBuilder(1 << 16);
        b.append("# a trefoil knot tube written by rt generate knot: ").append(2L * along * round).append(" triangles\n");
        b.append("o knot\n");
        double[] p = new double[3], t = new double[3], n = new double[3], bn = new double[3];
        for (int i = 0; i < along; i++) {
            frame(2 * Math.PI * i / along, p, t, n, bn);
            for (int j = 0; j < round; j++) {
                double a = 2 * Math.PI * j / round, c = Math.cos(a), s = Math.sin(a);
                double nx = c * n[0] + s * bn[0], ny = c * n[1] + s * bn[1], nz = c * n[2] + s * bn[2];
                b.append('v');
                triple(b, p[0] + TUBE * nx, p[1] + TUBE * ny, p[2] + TUBE * nz);
                b.append("vn");
                triple(b, nx, ny, nz);
            }
            if (b.length() > 1 << 15) flush(out, b);
        }
        for (int i = 0; i < along; i++) {
            int i2 = (i + 1) % along;
            for (int j = 0; j < round; j++) {
                int j2 = (j + 1) % round;
                // counter-clockwise seen from outside: round the tube, then along it ((−s n + c b) × t = c n + s b, outwards)
                int v1 = 1 + i * round + j, v2 = 1 + i * round + j2, v3 = 1 + i2 * round + j2, v4 = 1 + i2 * round + j;
                b.append("f ").append(v1).append("//").append(v1).append(' ').append(v2).append("//").append(v2).append(' ')
                        .append(v3).append("//").append(v3).append(' ').append(v4).append("//").append(v4).append('\n');
            }
            if (b.length() > 1 << 15) flush(out, b);
        }
        flush(out, b);
    }

    /**
     * The curve's point {@code p} at t, its unit tangent {@code tan}, and the cross-section's
     * axes: {@code n}, the direction from the core circle to the curve made normal to the
     * tangent, and {@code b} = tan × n.
     */
    static void frame(double t, double[] p, double[] tan, double[] n, double[] b) {
        double c2 = Math.cos(2 * t), s2 = Math.sin(2 * t), c3 = Math.cos(3 * t), s3 = Math.sin(3 * t);
        double rr = CORE + OFFSET * c3;
        p[0] = rr * c2;
        p[1] = rr * s2;
        p[2] = OFFSET * s3;
        // dc/dt
        tan[0] = -3 * OFFSET * s3 * c2 - 2 * rr * s2;
        tan[1] = -3 * OFFSET * s3 * s2 + 2 * rr * c2;
        tan[2] = 3 * OFFSET * c3;
        normalize(tan);
        // from the core circle's point (CORE cos 2t, CORE sin 2t, 0) to the curve
        n[0] = c3 * c2;
        n[1] = c3 * s2;
        n[2] = s3;
        double d = n[0] * tan[0] + n[1] * tan[1] + n[2] * tan[2];
        for (int k = 0; k < 3; k++) n[k] -= d * tan[k];
        normalize(n);
        b[0] = tan[1] * n[2] - tan[2] * n[1];
        b[1] = tan[2] * n[0] - tan[0] * n[2];
        b[2] = tan[0] * n[1] - tan[1] * n[0];
    }

    private static void normalize(double[] v) {
        double l = Math.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
        for (int k = 0; k < 3; k++) v[k] /= l;
    }

    private static void triple(StringBuilder b, double x, double y, double z) {
        b.append(' ');
        SceneText.appendFixed(b, x);
        b.append(' ');
        SceneText.appendFixed(b, y);
        b.append(' ');
        SceneText.appendFixed(b, z);
        b.append('\n');
    }

    private static void flush(Writer out, StringBuilder b) throws IOException {
        out.append(b);
        b.setLength(0);
    }
}
