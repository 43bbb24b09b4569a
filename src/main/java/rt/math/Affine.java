package rt.math;

import java.util.Arrays;

/**
 * An affine transform of 3-space: the top three rows of a 4×4 matrix whose last row is
 * 0 0 0 1, stored row-major as m[0..11] (m[3], m[7], m[11] are the translation).
 * Immutable.
 */
public final class Affine {
    public static final Affine IDENTITY = new Affine(new double[] {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0});

    private final double[] m;

    private Affine(double[] m) { this.m = m; }

    /** The transform with these 12 entries (rows 1–3 of the 4×4, row-major). */
    public static Affine of(double... rows) {
        if (rows.length != 12) throw new IllegalArgumentException("an affine transform has 12 entries");
        return new Affine(rows.clone());
    }

    public static Affine translation(double x, double y, double z) {
        return new Affine(new double[] {1, 0, 0, x, 0, 1, 0, y, 0, 0, 1, z});
    }

    public static Affine scale(double x, double y, double z) {
        return new Affine(new double[] {x, 0, 0, 0, 0, y, 0, 0, 0, 0, z, 0});
    }

    /** Right-handed rotation about the x axis by {@code degrees}. */
    public static Affine rotationX(double degrees) {
        double c = cosDeg(degrees), s = sinDeg(degrees);
        return new Affine(new double[] {1, 0, 0, 0, 0, c, -s, 0, 0, s, c, 0});
    }

    public static Affine rotationY(double degrees) {
        double c = cosDeg(degrees), s = sinDeg(degrees);
        return new Affine(new double[] {c, 0, s, 0, 0, 1, 0, 0, -s, 0, c, 0});
    }

    public static Affine rotationZ(double degrees) {
        double c = cosDeg(degrees), s = sinDeg(degrees);
        return new Affine(new double[] {c, -s, 0, 0, s, c, 0, 0, 0, 0, 1, 0});
    }

    /** The spec's {@code rx} rotation: R_z(rz)·R_x(rx)·R_y(ry), so R_y acts first. */
    public static Affine eulerRotation(double rx, double ry, double rz) {
        return rotationZ(rz).times(rotationX(rx)).times(rotationY(ry));
    }

    // Exact values at multiples of 90° keep axis-aligned rotations free of 1e-17 residue.
    private static double cosDeg(double d) {
        double r = d % 360;
        if (r % 90 == 0) return new double[] {1, 0, -1, 0}[(int) Math.floorMod((long) (r / 90), 4)];
        return Math.cos(Math.toRadians(d));
    }

    private static double sinDeg(double d) {
        double r = d % 360;
        if (r % 90 == 0) return new double[] {0, 1, 0, -1}[(int) Math.floorMod((long) (r / 90), 4)];
        return Math.sin(Math.toRadians(d));
    }

    public double get(int row, int col) { return m[row * 4 + col]; }

    /** A copy of the 12 entries. */
    public double[] toArray() { return m.clone(); }

    /** Copies the 12 entries into {@code out} at {@code offset}. */
    public void copyInto(double[] out, int offset) { System.arraycopy(m, 0, out, offset, 12); }

    /** this·o: o applies first. */
    public Affine times(Affine o) {
        double[] a = m, b = o.m, r = new double[12];
        for (int i = 0; i < 3; i++) {
            for (int j = 0; j < 4; j++) {
                double s = a[i * 4] * b[j] + a[i * 4 + 1] * b[4 + j] + a[i * 4 + 2] * b[8 + j];
                if (j == 3) s += a[i * 4 + 3];
                r[i * 4 + j] = s;
            }
        }
        return new Affine(r);
    }

    public boolean isIdentity() { return Arrays.equals(m, IDENTITY.m); }

    /** The determinant of the linear part. */
    public double determinant() {
        return m[0] * (m[5] * m[10] - m[6] * m[9])
                - m[1] * (m[4] * m[10] - m[6] * m[8])
                + m[2] * (m[4] * m[9] - m[5] * m[8]);
    }

    /**
     * Whether the linear part is too close to singular to invert: its determinant is zero or
     * negligible against the size of its entries (relative test, so scale does not matter).
     */
    public boolean isSingular() {
        double n = 0;
        for (int i = 0; i < 3; i++) for (int j = 0; j < 3; j++) n = Math.max(n, Math.abs(m[i * 4 + j]));
        double det = determinant();
        return !(Math.abs(det) > 1e-12 * n * n * n) || !Double.isFinite(det);
    }

    /** The inverse; the caller checks {@link #isSingular()} first. */
    public Affine inverse() {
        double det = determinant();
        double[] r = new double[12];
        // adjugate of the 3×3 linear part divided by the determinant
        r[0] = (m[5] * m[10] - m[6] * m[9]) / det;
        r[1] = (m[2] * m[9] - m[1] * m[10]) / det;
        r[2] = (m[1] * m[6] - m[2] * m[5]) / det;
        r[4] = (m[6] * m[8] - m[4] * m[10]) / det;
        r[5] = (m[0] * m[10] - m[2] * m[8]) / det;
        r[6] = (m[2] * m[4] - m[0] * m[6]) / det;
        r[8] = (m[4] * m[9] - m[5] * m[8]) / det;
        r[9] = (m[1] * m[8] - m[0] * m[9]) / det;
        r[10] = (m[0] * m[5] - m[1] * m[4]) / det;
        // translation: −L⁻¹·t
        for (int i = 0; i < 3; i++) {
            r[i * 4 + 3] = -(r[i * 4] * m[3] + r[i * 4 + 1] * m[7] + r[i * 4 + 2] * m[11]);
        }
        return new Affine(r);
    }

    public Vec3 applyToPoint(Vec3 p) {
        return new Vec3(
                m[0] * p.x() + m[1] * p.y() + m[2] * p.z() + m[3],
                m[4] * p.x() + m[5] * p.y() + m[6] * p.z() + m[7],
                m[8] * p.x() + m[9] * p.y() + m[10] * p.z() + m[11]);
    }

    public Vec3 applyToVector(Vec3 v) {
        return new Vec3(
                m[0] * v.x() + m[1] * v.y() + m[2] * v.z(),
                m[4] * v.x() + m[5] * v.y() + m[6] * v.z(),
                m[8] * v.x() + m[9] * v.y() + m[10] * v.z());
    }

    /** Applies the transpose of the linear part: with the inverse, this maps normals. */
    public Vec3 applyTransposeToVector(Vec3 v) {
        return new Vec3(
                m[0] * v.x() + m[4] * v.y() + m[8] * v.z(),
                m[1] * v.x() + m[5] * v.y() + m[9] * v.z(),
                m[2] * v.x() + m[6] * v.y() + m[10] * v.z());
    }

    @Override public boolean equals(Object o) { return o instanceof Affine a && Arrays.equals(m, a.m); }
    @Override public int hashCode() { return Arrays.hashCode(m); }
    @Override public String toString() { return "Affine" + Arrays.toString(m); }
}
