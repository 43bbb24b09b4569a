package rt.render;

import rt.accel.Hit;
import rt.accel.Intersector;
import rt.accel.SceneGeometry;

/**
 * Whitted-style shading (RTS-SPEC §3) for one thread: finds the nearest hit of a ray and
 * returns its colour, clamped to [0, 1] per channel, recursing for mirror reflection.
 *
 * <pre>
 * colour = k_a·I + Σ_L [n·l > 0, unshadowed] (k_d·I_L·(n·l) + k_s·I_L·max(0, n·h)^p) + k_s·trace(r)
 * </pre>
 *
 * <p>The {@code probe…} methods are empty hooks at the steps of that computation, which
 * {@link ProbedTracer} overrides to explain a pixel with the very arithmetic that renders
 * it. While no subclass is loaded (any render that explains nothing), HotSpot's
 * class-hierarchy analysis inlines them to nothing: the render pays no test per ray.
 */
class Tracer {
    /** A mirror branch whose weight (product of k_s so far) is below this cannot change a pixel. */
    static final double NEGLIGIBLE_WEIGHT = 1e-6;
    /** Shadow rays in reference mode ignore occluders this close (in segment parameter), as the course's solution did. */
    static final double REFERENCE_SHADOW_EPSILON = 0.001;
    /**
     * Secondary rays leave the surface by this much times max(1, |o|∞, |x|∞) (RTS-SPEC §3, §5):
     * 2^-40 ≈ 9e-13 is thousands of ulps of that magnitude, far above the error of x = o + t·d,
     * and at |x| = 10^4 only 1e-8, so a radius-0.0001 object there renders as it does at the
     * origin (1e-9 moved its shadow edges by a tenth of its radius). The reference images are
     * reproduced as well as with 1e-9.
     */
    static final double RELATIVE_OFFSET = 0x1p-40;

    final SceneData s;
    final Intersector isect;
    private final Hit hit = new Hit();
    /** Scratch for {@link SceneGeometry#triangleNormals}: facet normal, then three corner normals. */
    private final double[] triangleNormals = new double[12];
    long primaryRays, shadowRays, reflectionRays;
    /** Colours that were NaN or infinite before clamping: always 0 unless a bug (RTS-SPEC §5; read by tests). */
    long nonFiniteColours;

    Tracer(SceneData s) {
        this.s = s;
        this.isect = new Intersector(s.geometry, s.acceleration());
    }

    /** Colour of the ray o + t·d (t > 0) at recursion depth 0 into out[0..2]. */
    void tracePrimary(double ox, double oy, double oz, double dx, double dy, double dz, double[] out) {
        primaryRays++;
        trace(ox, oy, oz, dx, dy, dz, 0, 1, -1, out);
    }

    /** {@code fromSphere}: the sphere whose outside the ray leaves (it cannot meet it again), or −1. */
    private void trace(double ox, double oy, double oz, double dx, double dy, double dz,
            long depth, double weight, int fromSphere, double[] out) {
        probeRay(depth, weight, ox, oy, oz, dx, dy, dz);
        isect.ignoreSphere(fromSphere);
        if (!isect.nearest(ox, oy, oz, dx, dy, dz, 0, Double.POSITIVE_INFINITY, hit)) {
            out[0] = out[1] = out[2] = 0;
            probeColour(0, 0, 0, out);
            return;
        }
        final double t = hit.t;
        final double x = ox + t * dx, y = oy + t * dy, z = oz + t * dz;

        // geometric normal (gx, gy, gz) and shading normal (nx, ny, nz), both world space
        double gx, gy, gz, nx, ny, nz;
        int material;
        boolean blended = false; // a curved triangle's shading normal differs from the geometric one
        final SceneGeometry g = s.geometry;
        switch (hit.kind) {
            case Hit.SPHERE -> {
                // world normal = (world→unit linear part)ᵀ · (hit point in unit-sphere space)
                double[] a = g.sphereToUnit;
                int o = 12 * hit.index;
                double qx = a[o] * x + a[o + 1] * y + a[o + 2] * z + a[o + 3];
                double qy = a[o + 4] * x + a[o + 5] * y + a[o + 6] * z + a[o + 7];
                double qz = a[o + 8] * x + a[o + 9] * y + a[o + 10] * z + a[o + 11];
                gx = a[o] * qx + a[o + 4] * qy + a[o + 8] * qz;
                gy = a[o + 1] * qx + a[o + 5] * qy + a[o + 9] * qz;
                gz = a[o + 2] * qx + a[o + 6] * qy + a[o + 10] * qz;
                double inv = 1 / Math.sqrt(gx * gx + gy * gy + gz * gz);
                gx *= inv;
                gy *= inv;
                gz *= inv;
                nx = gx;
                ny = gy;
                nz = gz;
                material = g.sphereMaterial[hit.index];
            }
            case Hit.PLANE -> {
                int o = 6 * hit.index;
                gx = nx = g.planes[o + 3];
                gy = ny = g.planes[o + 4];
                gz = nz = g.planes[o + 5];
                material = g.planeMaterial[hit.index];
            }
            default -> {
                final double[] n = triangleNormals;
                g.triangleNormals(hit.instance, hit.index, n);
                gx = n[0];
                gy = n[1];
                gz = n[2];
                if (n[3] == 0 && n[4] == 0 && n[5] == 0) { // flat
                    nx = gx;
                    ny = gy;
                    nz = gz;
                } else { // curved: the linear blend of the unit corner normals
                    blended = true;
                    nx = hit.wa * n[3] + hit.wb * n[6] + hit.wc * n[9];
                    ny = hit.wa * n[4] + hit.wb * n[7] + hit.wc * n[10];
                    nz = hit.wa * n[5] + hit.wb * n[8] + hit.wc * n[11];
                    if (s.precise) { // classic Phong shading; reference mode keeps the blend's length
                        double inv = 1 / Math.sqrt(nx * nx + ny * ny + nz * nz);
                        nx *= inv;
                        ny *= inv;
                        nz *= inv;
                    }
                }
                material = g.triangleMaterial(hit.instance, hit.index);
            }
        }
        // two-sided surfaces: both normals face the incoming ray (a sphere knows which side it
        // was met from, which stays right for tangent rays where the sign of g·d is noise)
        boolean outside = true;
        if (hit.kind == Hit.SPHERE ? hit.inside : gx * dx + gy * dy + gz * dz > 0) {
            outside = false;
            gx = -gx;
            gy = -gy;
            gz = -gz;
            nx = -nx;
            ny = -ny;
            nz = -nz;
        }

        // Rays leaving a sphere's outside (shadow rays towards lights it faces, the mirror
        // ray) cannot meet that sphere again, it being convex: skip testing it.
        final int convexFrom = outside && hit.kind == Hit.SPHERE ? hit.index : -1;
        isect.ignoreSphere(convexFrom);

        final double[] m = g.materials;
        final int mo = material * 10;
        final double ambient = s.ambient;
        double r = m[mo] * ambient, gr = m[mo + 1] * ambient, b = m[mo + 2] * ambient;
        final double ksr = m[mo + 6], ksg = m[mo + 7], ksb = m[mo + 8];
        probeHit(hit, x, y, z, gx, gy, gz, nx, ny, nz, outside, material, r, gr, b);

        if (s.lightCount > 0 && (s.diffuse || s.specular || !s.skipWork)) { // ambient only: no loop
            double dlen = Math.sqrt(dx * dx + dy * dy + dz * dz);
            double vx = -dx / dlen, vy = -dy / dlen, vz = -dz / dlen;
            double offset = RELATIVE_OFFSET * magnitude(ox, oy, oz, x, y, z);
            for (int L = 0; L < s.lightCount; L++) {
                double lx, ly, lz, toLightX = 0, toLightY = 0, toLightZ = 0;
                boolean point = s.lightIsPoint[L];
                int lo = 3 * L;
                if (point) {
                    toLightX = s.lightVector[lo] - x;
                    toLightY = s.lightVector[lo + 1] - y;
                    toLightZ = s.lightVector[lo + 2] - z;
                    double dist = Math.sqrt(toLightX * toLightX + toLightY * toLightY + toLightZ * toLightZ);
                    if (dist == 0) continue; // a light exactly at the point lights no direction
                    lx = toLightX / dist;
                    ly = toLightY / dist;
                    lz = toLightZ / dist;
                } else {
                    lx = s.lightVector[lo];
                    ly = s.lightVector[lo + 1];
                    lz = s.lightVector[lo + 2];
                }
                double nl = nx * lx + ny * ly + nz * lz;
                probeLight(L, lx, ly, lz, nl);
                boolean faces = nl > 0;
                if (!faces && s.skipWork) continue; // n·l ≤ 0: no contribution, so no shadow ray
                if ((s.shadows || !s.skipWork)
                        && shadowed(x, y, z, gx, gy, gz, lx, ly, lz, toLightX, toLightY, toLightZ, point, offset) && s.shadows) {
                    continue;
                }
                if (!faces) continue;
                double intensity = s.lightIntensity[L];
                if (s.diffuse) {
                    double k = intensity * nl;
                    double cr = m[mo + 3] * k, cg = m[mo + 4] * k, cb = m[mo + 5] * k;
                    r += cr;
                    gr += cg;
                    b += cb;
                    probeDiffuse(cr, cg, cb);
                }
                if (s.specular) {
                    double hx = lx + vx, hy = ly + vy, hz = lz + vz;
                    double hl = Math.sqrt(hx * hx + hy * hy + hz * hz);
                    double nh = hl == 0 ? 0 : (nx * hx + ny * hy + nz * hz) / hl;
                    if (nh > 0) {
                        double k = intensity * power(nh, m[mo + 9]);
                        double cr = ksr * k, cg = ksg * k, cb = ksb * k;
                        r += cr;
                        gr += cg;
                        b += cb;
                        probeSpecular(nh, cr, cg, cb);
                    }
                }
            }
        }

        double ks = Math.max(ksr, Math.max(ksg, ksb));
        if (depth < s.maxDepth && (ks > 0 || !s.skipWork) && (ks == 0 || weight * ks >= NEGLIGIBLE_WEIGHT)) {
            // r = d − 2(d·n)n with the unit shading normal and unit d
            double nlen = Math.sqrt(nx * nx + ny * ny + nz * nz);
            double ux = nx / nlen, uy = ny / nlen, uz = nz / nlen;
            double dlen = Math.sqrt(dx * dx + dy * dy + dz * dz);
            double ddx = dx / dlen, ddy = dy / dlen, ddz = dz / dlen;
            double dn = ddx * ux + ddy * uy + ddz * uz;
            double rx = ddx - 2 * dn * ux, ry = ddy - 2 * dn * uy, rz = ddz - 2 * dn * uz;
            double offset = RELATIVE_OFFSET * magnitude(ox, oy, oz, x, y, z);
            // Leave on the incoming side (g faces it, and r·g = −d·g ≥ 0 there), unless a curved
            // triangle's blended normal sends r through the surface. Not the sign of r·g alone:
            // for a ray tangent to a sphere it is rounding noise and could start r inside.
            boolean through = blended && rx * gx + ry * gy + rz * gz < 0;
            double side = through ? -offset : offset;
            reflectionRays++;
            trace(x + side * gx, y + side * gy, z + side * gz, rx, ry, rz, depth + 1, weight * ks, convexFrom, out);
            r += ksr * out[0];
            gr += ksg * out[1];
            b += ksb * out[2];
        }
        if (!Double.isFinite(r + gr + b)) nonFiniteColours++;
        out[0] = clamp(r);
        out[1] = clamp(gr);
        out[2] = clamp(b);
        probeColour(r, gr, b, out);
    }

    private boolean shadowed(double x, double y, double z, double gx, double gy, double gz,
            double lx, double ly, double lz, double tlx, double tly, double tlz, boolean point, double offset) {
        shadowRays++;
        if (!s.precise) {
            // the spec's reference rule: x + t(q − x), t in (0.001, 1); directional x + t·l, t > 0.001
            return point
                    ? occluded(x, y, z, tlx, tly, tlz, REFERENCE_SHADOW_EPSILON, 1)
                    : occluded(x, y, z, lx, ly, lz, REFERENCE_SHADOW_EPSILON, Double.POSITIVE_INFINITY);
        }
        // precise: start beyond the hit point's rounding error, on the light's side of the surface
        double side = gx * lx + gy * ly + gz * lz >= 0 ? offset : -offset;
        double sx = x + side * gx, sy = y + side * gy, sz = z + side * gz;
        if (point) {
            double qx = x + tlx, qy = y + tly, qz = z + tlz;
            return occluded(sx, sy, sz, qx - sx, qy - sy, qz - sz, 0, 1 - 1e-9);
        }
        return occluded(sx, sy, sz, lx, ly, lz, 0, Double.POSITIVE_INFINITY);
    }

    /** The shadow ray's query, o + t·d for t in (tMin, tMax): one place for the probe to see it. */
    private boolean occluded(double ox, double oy, double oz, double dx, double dy, double dz, double tMin, double tMax) {
        boolean blocked = isect.occluded(ox, oy, oz, dx, dy, dz, tMin, tMax);
        probeShadowRay(ox, oy, oz, dx, dy, dz, tMin, tMax, blocked);
        return blocked;
    }

    // ---- probe hooks: empty here; see ProbedTracer ------------------------------------------

    /** A ray is traced: a camera ray at depth 0, a mirror ray below; {@code weight} is the product of k_s above it. */
    void probeRay(long depth, double weight, double ox, double oy, double oz, double dx, double dy, double dz) {}

    /**
     * The ray met {@code hit} at point x with the geometric and shading normals g and n (turned
     * to face the ray), from the outside or not, with this material; (r, g, b) = the ambient term.
     */
    void probeHit(Hit hit, double x, double y, double z, double gx, double gy, double gz, double nx, double ny, double nz,
            boolean outside, int material, double r, double g, double b) {}

    /** Light L (of {@link SceneData}) is towards the unit l from the hit point, with n·l = {@code nl}. */
    void probeLight(int light, double lx, double ly, double lz, double nl) {}

    /** The shadow ray o + t·d, t in (tMin, tMax), towards the last light, found an occluder or not. */
    void probeShadowRay(double ox, double oy, double oz, double dx, double dy, double dz, double tMin, double tMax,
            boolean occluded) {}

    /** The last light's diffuse term, as added to the colour. */
    void probeDiffuse(double r, double g, double b) {}

    /** The last light's specular term, as added to the colour, with n·h. */
    void probeSpecular(double nh, double r, double g, double b) {}

    /** The ray's colour: the sum (r, g, b) before clamping and the clamped colour in out. */
    void probeColour(double r, double g, double b, double[] out) {}

    /** The primary ray about to be traced is the sample at image position (sx, sy). */
    void probeSample(double sx, double sy) {}

    /** max(1, |o|∞, |x|∞): x = o + t·d is accurate to a few ulps of this (RTS-SPEC §5). */
    private static double magnitude(double ox, double oy, double oz, double x, double y, double z) {
        double m = Math.max(Math.abs(ox), Math.max(Math.abs(oy), Math.abs(oz)));
        return Math.max(1, Math.max(m, Math.max(Math.abs(x), Math.max(Math.abs(y), Math.abs(z)))));
    }

    /**
     * x^p, by repeated squaring for the whole exponents 1–128 of the format (a tenth of
     * Math.pow's cost, within a few ulps of it), by Math.pow for any other.
     */
    static double power(double x, double p) {
        int n = (int) p;
        if (n != p || n < 1 || n > 128) return Math.pow(x, p);
        double r = 1, b = x;
        while (true) {
            if ((n & 1) != 0) r *= b;
            n >>= 1;
            if (n == 0) return r;
            b *= b;
        }
    }

    private static double clamp(double c) {
        return c > 1 ? 1 : c > 0 ? c : 0; // NaN → 0
    }
}
