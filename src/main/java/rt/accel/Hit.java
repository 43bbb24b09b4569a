package rt.accel;

/** The nearest hit found so far along a ray; one per thread, reused for every ray. */
public final class Hit {
    public static final int SPHERE = 0, TRIANGLE = 1, PLANE = 2;

    /** Ray parameter of the hit. */
    public double t;
    /** {@link #SPHERE}, {@link #TRIANGLE} or {@link #PLANE}. */
    public int kind;
    /** Index of the primitive within its kind; for a triangle, within its instance's mesh. */
    public int index;
    /**
     * For a sphere: whether the ray met it at the far root, leaving it — so it sees the inside.
     * Exact where the sign of n·d is not: a ray tangent to the sphere meets the near root.
     */
    public boolean inside;
    /** For a triangle: the mesh instance it was hit in (see {@link SceneGeometry#triangleNormals}). */
    public int instance;
    /** Barycentric weights of a triangle's corners a, b, c. */
    public double wa, wb, wc;

    /** A copy of this hit as it is now (the original is reused for the next ray). */
    public Hit copy() {
        Hit h = new Hit();
        h.t = t;
        h.kind = kind;
        h.index = index;
        h.inside = inside;
        h.instance = instance;
        h.wa = wa;
        h.wb = wb;
        h.wc = wc;
        return h;
    }
}
