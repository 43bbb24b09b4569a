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
    /** For a triangle: the mesh instance it was hit in (see {@link SceneGeometry#triangleNormals(Hit, double[])}). */
    public int instance;
    /** Barycentric weights of a triangle's corners a, b, c. */
    public double wa, wb, wc;
    /**
     * How many nested levels down the hit lies (0: in the world, where {@link #index} and
     * {@link #instance} are the world's; see {@link SceneGeometry}). Below the world, the
     * child instance taken at each level is path[0..depth−1] and the level reached is
     * {@link #level}, whose arrays index and instance refer to.
     */
    public int depth;
    public int[] path = new int[8];
    public SceneGeometry level;
    /** For a nested hit (made when the search ends): a sphere's world → unit sphere map, or a triangle's mesh ↔ world maps. */
    public final double[] sphereToUnit = new double[12], meshToWorld = new double[12], worldToMesh = new double[12];
    /** Scratch for composing those. */
    final double[] scratch = new double[12], scratch2 = new double[12];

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
        h.depth = depth;
        h.path = path.clone();
        h.level = level;
        System.arraycopy(sphereToUnit, 0, h.sphereToUnit, 0, 12);
        System.arraycopy(meshToWorld, 0, h.meshToWorld, 0, 12);
        System.arraycopy(worldToMesh, 0, h.worldToMesh, 0, 12);
        return h;
    }
}
