package rt.accel;

/**
 * Finds where rays meet a {@link SceneGeometry}: the nearest hit, or whether anything at all
 * lies on a segment (shadow rays, which stop at the first). Not thread-safe: each rendering
 * thread has its own, sharing the immutable geometry and BVH.
 *
 * <p>Rays are o + t·d with any non-zero d (not necessarily unit); hits count for t strictly
 * inside (tMin, tMax). Planes are unbounded and are tested outside the BVH; a scene with few
 * bounded primitives is searched without one.
 */
public final class Intersector {
    /** Below this many spheres and triangles a linear search beats the BVH. */
    public static final int BVH_THRESHOLD = 8;
    /** Widens box exits by 2γ₃ so rounding never culls a box the ray touches (pbrt-v4 §6.8). */
    private static final double BOX_ROBUST = 1 + 2 * (3 * 0x1p-53) / (1 - 3 * 0x1p-53);

    private final SceneGeometry g;
    private final Bvh bvh;
    private final int[] stack = new int[2 * Bvh.MAX_DEPTH + 8];

    // the current ray and its precomputed forms
    private double ox, oy, oz, dx, dy, dz, ix, iy, iz;
    private int kx, ky, kz;
    private double shx, shy, shz;
    // barycentrics of the last triangle hit by triangle(); whether sphere() last returned its far root
    private double ua, ub, uc;
    private boolean farRoot;

    public Intersector(SceneGeometry g, Bvh bvh) {
        this.g = g;
        this.bvh = bvh;
    }

    /** The BVH to use for {@code g}, or null where a linear search is faster. */
    public static Bvh accelerate(SceneGeometry g) {
        return g.boundedCount() < BVH_THRESHOLD ? null : Bvh.build(g);
    }

    private void setRay(double ox, double oy, double oz, double dx, double dy, double dz) {
        this.ox = ox;
        this.oy = oy;
        this.oz = oz;
        this.dx = dx;
        this.dy = dy;
        this.dz = dz;
        ix = 1 / dx;
        iy = 1 / dy;
        iz = 1 / dz;
        // watertight triangle set-up (Woop, Benthin, Wald, JCGT 2013): shear so the ray is +z
        double ax = Math.abs(dx), ay = Math.abs(dy), az = Math.abs(dz);
        kz = ax > ay ? (ax > az ? 0 : 2) : (ay > az ? 1 : 2);
        kx = kz == 2 ? 0 : kz + 1;
        ky = kx == 2 ? 0 : kx + 1;
        double dkz = comp(kz, dx, dy, dz);
        if (dkz < 0) {
            int swap = kx;
            kx = ky;
            ky = swap;
        }
        shx = comp(kx, dx, dy, dz) / dkz;
        shy = comp(ky, dx, dy, dz) / dkz;
        shz = 1 / dkz;
    }

    private static double comp(int k, double x, double y, double z) {
        return k == 0 ? x : k == 1 ? y : z;
    }

    /** Finds the nearest hit in (tMin, tMax); fills {@code hit} and returns true if there is one. */
    public boolean nearest(double ox, double oy, double oz, double dx, double dy, double dz,
            double tMin, double tMax, Hit hit) {
        setRay(ox, oy, oz, dx, dy, dz);
        double best = tMax;
        boolean found = false;
        if (bvh == null) {
            for (int i = 0, n = g.boundedCount(); i < n; i++) {
                double t = primitive(i, tMin, best);
                if (t < best) {
                    best = t;
                    record(hit, i, t);
                    found = true;
                }
            }
        } else if (bvh.nodeCount > 0) {
            int sp = 0, node = 0;
            final double[] box = bvh.box;
            while (true) {
                if (boxHit(box, 6 * node, tMin, best)) {
                    int c = bvh.count[node];
                    if (c > 0) {
                        int first = bvh.link[node];
                        for (int k = first; k < first + c; k++) {
                            int p = bvh.primitives[k];
                            double t = primitive(p, tMin, best);
                            if (t < best) {
                                best = t;
                                record(hit, p, t);
                                found = true;
                            }
                        }
                    } else {
                        int a = bvh.axis[node];
                        boolean negative = a == 0 ? dx < 0 : a == 1 ? dy < 0 : dz < 0;
                        if (negative) {
                            stack[sp++] = node + 1;
                            node = bvh.link[node];
                        } else {
                            stack[sp++] = bvh.link[node];
                            node = node + 1;
                        }
                        continue;
                    }
                }
                if (sp == 0) break;
                node = stack[--sp];
            }
        }
        for (int i = 0; i < g.planeCount; i++) {
            double t = plane(i, tMin, best);
            if (t < best) {
                best = t;
                hit.t = t;
                hit.kind = Hit.PLANE;
                hit.index = i;
                found = true;
            }
        }
        return found;
    }

    /** Whether any surface lies at t in (tMin, tMax) along the ray. */
    public boolean occluded(double ox, double oy, double oz, double dx, double dy, double dz,
            double tMin, double tMax) {
        setRay(ox, oy, oz, dx, dy, dz);
        for (int i = 0; i < g.planeCount; i++) if (plane(i, tMin, tMax) < tMax) return true;
        if (bvh == null) {
            for (int i = 0, n = g.boundedCount(); i < n; i++) if (primitive(i, tMin, tMax) < tMax) return true;
            return false;
        }
        if (bvh.nodeCount == 0) return false;
        int sp = 0, node = 0;
        final double[] box = bvh.box;
        while (true) {
            if (boxHit(box, 6 * node, tMin, tMax)) {
                int c = bvh.count[node];
                if (c > 0) {
                    int first = bvh.link[node];
                    for (int k = first; k < first + c; k++) {
                        if (primitive(bvh.primitives[k], tMin, tMax) < tMax) return true;
                    }
                } else {
                    stack[sp++] = bvh.link[node];
                    node = node + 1;
                    continue;
                }
            }
            if (sp == 0) return false;
            node = stack[--sp];
        }
    }

    private void record(Hit hit, int p, double t) {
        hit.t = t;
        if (p < g.sphereCount) {
            hit.kind = Hit.SPHERE;
            hit.index = p;
            hit.inside = farRoot;
        } else {
            hit.kind = Hit.TRIANGLE;
            hit.index = p - g.sphereCount;
            hit.wa = ua;
            hit.wb = ub;
            hit.wc = uc;
        }
    }

    private double primitive(int p, double tMin, double tMax) {
        return p < g.sphereCount ? sphere(p, tMin, tMax) : triangle(p - g.sphereCount, tMin, tMax);
    }

    private boolean boxHit(double[] b, int o, double tMin, double tMax) {
        // slab test; a NaN from 0·∞ (ray in a slab's plane) fails both comparisons and is ignored
        double t0 = (b[o] - ox) * ix, t1 = (b[o + 3] - ox) * ix;
        if (t0 > t1) { double s = t0; t0 = t1; t1 = s; }
        t1 *= BOX_ROBUST;
        if (t0 > tMin) tMin = t0;
        if (t1 < tMax) tMax = t1;
        t0 = (b[o + 1] - oy) * iy;
        t1 = (b[o + 4] - oy) * iy;
        if (t0 > t1) { double s = t0; t0 = t1; t1 = s; }
        t1 *= BOX_ROBUST;
        if (t0 > tMin) tMin = t0;
        if (t1 < tMax) tMax = t1;
        t0 = (b[o + 2] - oz) * iz;
        t1 = (b[o + 5] - oz) * iz;
        if (t0 > t1) { double s = t0; t0 = t1; t1 = s; }
        t1 *= BOX_ROBUST;
        if (t0 > tMin) tMin = t0;
        if (t1 < tMax) tMax = t1;
        return tMin <= tMax;
    }

    /**
     * Ray against sphere i, in the space where it is the unit sphere at the origin. With
     * f the origin there and u the unit direction, the roots of s² + 2(f·u)s + (f·f − 1) = 0
     * are found without cancellation (Haines et al., Ray Tracing Gems ch. 7): the
     * discriminant as 1 − ‖f − (f·u)u‖², the far root by the sign-matched sum, the near root
     * as c/q, and a discriminant within rounding of 0 taken as a tangent hit. Returns t, or +∞ if no root lies in (tMin, tMax).
     */
    double sphere(int i, double tMin, double tMax) {
        final double[] a = g.sphereToUnit;
        int o = 12 * i;
        double fx = a[o] * ox + a[o + 1] * oy + a[o + 2] * oz + a[o + 3];
        double fy = a[o + 4] * ox + a[o + 5] * oy + a[o + 6] * oz + a[o + 7];
        double fz = a[o + 8] * ox + a[o + 9] * oy + a[o + 10] * oz + a[o + 11];
        double gx = a[o] * dx + a[o + 1] * dy + a[o + 2] * dz;
        double gy = a[o + 4] * dx + a[o + 5] * dy + a[o + 6] * dz;
        double gz = a[o + 8] * dx + a[o + 9] * dy + a[o + 10] * dz;
        double len = Math.sqrt(gx * gx + gy * gy + gz * gz);
        double ux = gx / len, uy = gy / len, uz = gz / len;
        double b = fx * ux + fy * uy + fz * uz;
        double px = fx - b * ux, py = fy - b * uy, pz = fz - b * uz;
        double disc = 1 - (px * px + py * py + pz * pz);
        double ff = fx * fx + fy * fy + fz * fz;
        if (!(disc >= 0)) {
            // A tangent ray (discriminant exactly 0, which counts as a hit) computes as a few
            // ulps either side of 0: the error of ‖f − (f·u)u‖² is about 2ε‖f‖.
            if (!(disc >= -0x1p-50 * (1 + Math.sqrt(ff)))) return Double.POSITIVE_INFINITY;
            disc = 0;
        }
        double q = -(b + Math.copySign(Math.sqrt(disc), b));
        double c = ff - 1;
        double s0 = q, s1 = q != 0 ? c / q : 0;
        if (s0 > s1) { double s = s0; s0 = s1; s1 = s; }
        double t0 = s0 / len, t1 = s1 / len;
        if (t0 > tMin && t0 < tMax) {
            farRoot = false;
            return t0;
        }
        if (t1 > tMin && t1 < tMax) {
            farRoot = true;
            return t1;
        }
        return Double.POSITIVE_INFINITY;
    }

    /**
     * Watertight ray/triangle test (Woop, Benthin, Wald 2013): the triangle is sheared into
     * the ray's frame and the three edge functions are evaluated there; a point on an edge or
     * vertex shared by two triangles is inside at least one of them. The distance t is then
     * taken from the plane equation with the unit facet normal rather than from the sheared
     * coordinates: it is exact for axis-aligned triangles and a few ulps closer in general,
     * which matters where a shadow ray's crossing lies right at the reference's 0.001 cut-off
     * (the course's checkerboard). Returns t (and sets the barycentrics) or +∞.
     */
    double triangle(int i, double tMin, double tMax) {
        final double[] p = g.triangleCorners;
        int o = 9 * i;
        double ax = p[o + kx] - comp(kx, ox, oy, oz), ay = p[o + ky] - comp(ky, ox, oy, oz), az = p[o + kz] - comp(kz, ox, oy, oz);
        double bx = p[o + 3 + kx] - comp(kx, ox, oy, oz), by = p[o + 3 + ky] - comp(ky, ox, oy, oz), bz = p[o + 3 + kz] - comp(kz, ox, oy, oz);
        double cx = p[o + 6 + kx] - comp(kx, ox, oy, oz), cy = p[o + 6 + ky] - comp(ky, ox, oy, oz), cz = p[o + 6 + kz] - comp(kz, ox, oy, oz);
        ax -= shx * az;
        ay -= shy * az;
        bx -= shx * bz;
        by -= shy * bz;
        cx -= shx * cz;
        cy -= shy * cz;
        double u = cx * by - cy * bx;
        double v = ax * cy - ay * cx;
        double w = bx * ay - by * ax;
        if ((u < 0 || v < 0 || w < 0) && (u > 0 || v > 0 || w > 0)) return Double.POSITIVE_INFINITY;
        double det = u + v + w;
        if (det == 0) return Double.POSITIVE_INFINITY;
        // t from the plane equation with the unit facet normal: (a − o)·n / (d·n)
        final double[] fn = g.triangleFacet;
        double nx = fn[3 * i], ny = fn[3 * i + 1], nz = fn[3 * i + 2];
        double t = ((p[o] - ox) * nx + (p[o + 1] - oy) * ny + (p[o + 2] - oz) * nz) / (dx * nx + dy * ny + dz * nz);
        if (!(t > tMin && t < tMax)) return Double.POSITIVE_INFINITY;
        ua = u / det;
        ub = v / det;
        uc = w / det;
        return t;
    }

    /** Ray against plane i: t = (q − o)·n / (d·n); a ray parallel to the plane misses it. */
    double plane(int i, double tMin, double tMax) {
        final double[] p = g.planes;
        int o = 6 * i;
        double dn = dx * p[o + 3] + dy * p[o + 4] + dz * p[o + 5];
        if (dn == 0) return Double.POSITIVE_INFINITY;
        double t = ((p[o] - ox) * p[o + 3] + (p[o + 1] - oy) * p[o + 4] + (p[o + 2] - oz) * p[o + 5]) / dn;
        return t > tMin && t < tMax ? t : Double.POSITIVE_INFINITY;
    }
}
