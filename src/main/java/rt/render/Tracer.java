package rt.render;

import rt.accel.Hit;
import rt.accel.Intersector;
import rt.accel.SceneGeometry;

/**
 * Whitted-style shading (RTS-SPEC §3) for one thread: finds the nearest hit of a ray and
 * returns its colour, clamped to [0, 1] per channel, following its mirror reflections.
 *
 * <pre>
 * colour = k_a·I + Σ_L [n·l > 0, unshadowed] (k_d·I_L·(n·l) + k_s·I_L·max(0, n·h)^p) + k_s·trace(r)
 * </pre>
 *
 * A hit casts at most one mirror ray, so the recursion is a chain: {@link #shade} shades one
 * hit (its local colour L and mirror coefficient k_s go to the {@link MirrorChain}), {@link
 * #reflect} aims the next ray, and the chain evaluates the clamped colours from its far end
 * back, as the recursion would. A chain goes to depth m (RTS-SPEC §5), or stops earlier
 * where the rest of it can no longer change what the caller asked to know (see
 * {@link MirrorChain#settled}), and never beyond {@link Renderer#MAX_MIRROR_DEPTH}.
 *
 * <p>The {@code probe…} methods are empty hooks at the steps of that computation, which
 * {@link ProbedTracer} overrides to explain a pixel with the very arithmetic that renders
 * it. Each call is guarded by {@link #PROBES}, a constant: in a process that only renders
 * the JIT drops the calls while compiling, as it drops a disabled {@code assert}, so the
 * render's machine code is that of a tracer without hooks (even inlined to nothing, the
 * calls cost 0.6 % more instructions: docs/explain.md).
 */
class Tracer {
    /** Shadow rays in reference mode ignore occluders this close (in segment parameter), as the course's solution did. */
    static final double REFERENCE_SHADOW_EPSILON = 0.001;
    /**
     * Secondary rays leave the surface by this much times max(|o|∞, |x|∞), at least 1 in
     * reference mode ({@link #magnitude}; RTS-SPEC §3, §5):
     * 2^-40 ≈ 9e-13 is thousands of ulps of that magnitude, far above the error of x = o + t·d,
     * and at |x| = 10^4 only 1e-8, so a radius-0.0001 object there renders as it does at the
     * origin (1e-9 moved its shadow edges by a tenth of its radius). The reference images are
     * reproduced as well as with 1e-9.
     */
    static final double RELATIVE_OFFSET = 0x1p-40;
    /**
     * Whether the probe hooks are called: the system property {@value Renderer#PROBES_PROPERTY}
     * as it is when this class is first used ({@link Renderer#enableProbes}); only a process
     * that explains pixels (--explain, --window, the tests) sets it.
     */
    static final boolean PROBES = Boolean.getBoolean(Renderer.PROBES_PROPERTY);

    final SceneData s;
    final Intersector isect;
    private final Hit hit = new Hit();
    final MirrorChain chain = new MirrorChain();
    /** Scratch for {@link SceneGeometry#triangleNormals}: facet normal, then three corner normals. */
    private final double[] triangleNormals = new double[12];
    /** Scratch: a curved triangle's world corners, then the point of {@link #smoothSurface}. */
    private final double[] corners = new double[12];
    long primaryRays, shadowRays, reflectionRays;
    /** Colours that were NaN or infinite before clamping: always 0 unless a bug (RTS-SPEC §5; read by tests). */
    long nonFiniteColours;

    // the ray being traced, and the sphere whose outside it leaves (it cannot meet it again), or −1
    private double ox, oy, oz, dx, dy, dz;
    private int fromSphere;
    // what {@link #reflect} needs of the last hit shaded: the point, both normals (facing the ray)
    private double px, py, pz, gx, gy, gz, nx, ny, nz;
    private boolean blended;
    private int convexFrom;
    /**
     * Whether {@link #shade} found the unit view vector v = −d/|d| of the last hit (it does
     * where it lights the hit), and its offset for rays leaving it: {@link #reflect} needs
     * d/|d|, which is −v to the bit ((−a)/b = −(a/b) in IEEE arithmetic), and the same offset.
     */
    private boolean viewed;
    private double vx, vy, vz, offset;

    Tracer(SceneData s) {
        this.s = s;
        this.isect = new Intersector(s.geometry, s.acceleration());
    }

    /**
     * The colour of the ray o + t·d (t > 0) as the one sample of a pixel, into out[0..2]: its
     * mirror chain is followed until the rest of it cannot change the colour's 8-bit levels.
     */
    void tracePrimary(double ox, double oy, double oz, double dx, double dy, double dz, double[] out) {
        trace(ox, oy, oz, dx, dy, dz, MirrorChain.RESOLUTION, true, out);
    }

    /**
     * The colour of the ray o + t·d (t > 0) into out[0..2], and into out[3..5] how much more
     * the unfollowed rest of its mirror chain could add to each channel, at most
     * {@code tolerance} (0 where the chain was followed to its end).
     */
    void tracePrimary(double ox, double oy, double oz, double dx, double dy, double dz, double tolerance, double[] out) {
        trace(ox, oy, oz, dx, dy, dz, tolerance, false, out);
    }

    private void trace(double ox, double oy, double oz, double dx, double dy, double dz,
            double tolerance, boolean byteRule, double[] out) {
        primaryRays++;
        this.ox = ox;
        this.oy = oy;
        this.oz = oz;
        this.dx = dx;
        this.dy = dy;
        this.dz = dz;
        fromSphere = -1;
        chain.clear();
        boolean cut = false; // stopped before the chain's end: the rest could still add a little
        for (long depth = 0; shade(); depth++) {
            if (depth == s.maxDepth) break; // depth m: no mirror ray
            if (s.skipWork) {
                if (!chain.reflects()) break; // k_s = 0: no mirror ray
                if (chain.settled(tolerance, byteRule)) {
                    cut = true;
                    break;
                }
            }
            reflect();
        }
        nonFiniteColours += chain.colour(out);
        if (PROBES) probeChain(cut);
        if (out.length > 3) {
            for (int c = 0; c < 3; c++) out[3 + c] = cut ? chain.spread(c) : 0;
        }
    }

    /**
     * Shades the nearest hit of the current ray: adds its local colour (ambient and lights)
     * and mirror coefficient to the chain and keeps what {@link #reflect} needs. False if the
     * ray meets nothing (black: the chain ends).
     */
    private boolean shade() {
        final double ox = this.ox, oy = this.oy, oz = this.oz, dx = this.dx, dy = this.dy, dz = this.dz;
        if (PROBES) probeRay(ox, oy, oz, dx, dy, dz);
        isect.ignoreSphere(fromSphere);
        if (!isect.nearest(ox, oy, oz, dx, dy, dz, 0, Double.POSITIVE_INFINITY, hit)) return false;
        final double t = hit.t;
        final double x = ox + t * dx, y = oy + t * dy, z = oz + t * dz;

        // geometric normal (gx, gy, gz) and shading normal (nx, ny, nz), both world space
        double gx, gy, gz, nx, ny, nz;
        int material;
        boolean blended = false; // a curved triangle's shading normal differs from the geometric one
        final SceneGeometry g = s.geometry;
        switch (hit.kind) {
            case Hit.SPHERE -> {
                // world normal = (world→unit linear part)ᵀ · (hit point in unit-sphere space);
                // a sphere of a nested level has its world→unit map composed in the hit
                final boolean nested = hit.depth > 0;
                double[] a = nested ? hit.sphereToUnit : g.sphereToUnit;
                int o = nested ? 0 : 12 * hit.index;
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
                material = (nested ? hit.level : g).sphereMaterial[hit.index];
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
                g.triangleNormals(hit, n);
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
                material = g.material(hit);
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
        final int convexFrom = outside && hit.kind == Hit.SPHERE && hit.depth == 0 ? hit.index : -1;
        isect.ignoreSphere(convexFrom);

        final double[] m = g.materials;
        final int mo = material * 10;
        final double ambient = s.ambient;
        double r = m[mo] * ambient, gr = m[mo + 1] * ambient, b = m[mo + 2] * ambient;
        final double ksr = m[mo + 6], ksg = m[mo + 7], ksb = m[mo + 8];
        if (PROBES) probeHit(hit, x, y, z, gx, gy, gz, nx, ny, nz, outside, material, r, gr, b);

        boolean viewed = false;
        double vx = 0, vy = 0, vz = 0, offset = 0;
        if (s.lightCount > 0 && (s.diffuse || s.specular || !s.skipWork)) { // ambient only: no loop
            double dlen = Math.sqrt(dx * dx + dy * dy + dz * dz);
            vx = -dx / dlen;
            vy = -dy / dlen;
            vz = -dz / dlen;
            offset = RELATIVE_OFFSET * magnitude(ox, oy, oz, x, y, z);
            viewed = true;
            // where precise-mode shadow rays start: the hit point, or on a curved triangle the
            // smooth surface over it (else its flat facets shadow each other near the terminator)
            double sx = x, sy = y, sz = z;
            if (blended && s.precise && (s.shadows || !s.skipWork)) {
                smoothSurface(x, y, z, outside);
                sx = corners[9];
                sy = corners[10];
                sz = corners[11];
            }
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
                if (PROBES) probeLight(L, lx, ly, lz, nl);
                boolean faces = nl > 0;
                if (!faces && s.skipWork) continue; // n·l ≤ 0: no contribution, so no shadow ray
                if ((s.shadows || !s.skipWork)
                        && shadowed(x, y, z, sx, sy, sz, gx, gy, gz, lx, ly, lz, toLightX, toLightY, toLightZ, point, offset)
                        && s.shadows) {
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
                    if (PROBES) probeDiffuse(cr, cg, cb);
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
                        if (PROBES) probeSpecular(nh, cr, cg, cb);
                    }
                }
            }
        }
        chain.add(r, gr, b, ksr, ksg, ksb);

        this.px = x;
        this.py = y;
        this.pz = z;
        this.gx = gx;
        this.gy = gy;
        this.gz = gz;
        this.nx = nx;
        this.ny = ny;
        this.nz = nz;
        this.blended = blended;
        this.convexFrom = convexFrom;
        this.viewed = viewed;
        this.vx = vx;
        this.vy = vy;
        this.vz = vz;
        this.offset = offset;
        return true;
    }

    /** Makes the mirror ray of the last hit shaded the current ray: r = d − 2(d·n)n, unit shading normal and unit d. */
    private void reflect() {
        double nlen = Math.sqrt(nx * nx + ny * ny + nz * nz);
        double ux = nx / nlen, uy = ny / nlen, uz = nz / nlen;
        double ddx, ddy, ddz, offset;
        if (viewed) { // what shade found: the same doubles
            ddx = -vx;
            ddy = -vy;
            ddz = -vz;
            offset = this.offset;
        } else {
            double dlen = Math.sqrt(dx * dx + dy * dy + dz * dz);
            ddx = dx / dlen;
            ddy = dy / dlen;
            ddz = dz / dlen;
            offset = RELATIVE_OFFSET * magnitude(ox, oy, oz, px, py, pz);
        }
        double dn = ddx * ux + ddy * uy + ddz * uz;
        double rx = ddx - 2 * dn * ux, ry = ddy - 2 * dn * uy, rz = ddz - 2 * dn * uz;
        // Leave on the incoming side (g faces it, and r·g = −d·g ≥ 0 there), unless a curved
        // triangle's blended normal sends r through the surface. Not the sign of r·g alone:
        // for a ray tangent to a sphere it is rounding noise and could start r inside.
        boolean through = blended && rx * gx + ry * gy + rz * gz < 0;
        double side = through ? -offset : offset;
        reflectionRays++;
        ox = px + side * gx;
        oy = py + side * gy;
        oz = pz + side * gz;
        dx = rx;
        dy = ry;
        dz = rz;
        fromSphere = convexFrom;
    }

    /**
     * Whether light L is blocked as seen from hit point (x, y, z) with unit direction l
     * towards it and, for a point light, the vector tl from x to it. Precise-mode rays start
     * from (sx, sy, sz) instead, just off the surface on the light's side.
     */
    private boolean shadowed(double x, double y, double z, double sx, double sy, double sz, double gx, double gy, double gz,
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
        sx += side * gx;
        sy += side * gy;
        sz += side * gz;
        if (point) {
            double qx = x + tlx, qy = y + tly, qz = z + tlz;
            return occluded(sx, sy, sz, qx - sx, qy - sy, qz - sz, 0, 1 - 1e-9);
        }
        return occluded(sx, sy, sz, lx, ly, lz, 0, Double.POSITIVE_INFINITY);
    }

    /**
     * The shadow ray's query, o + t·d for t in (tMin, tMax): one place for {@link ProbedTracer}
     * to see it, by overriding (not a hook: kept under the JIT's 35-byte limit for inlining
     * a call that is not hot, it is inlined everywhere while no subclass is loaded).
     */
    boolean occluded(double ox, double oy, double oz, double dx, double dy, double dz, double tMin, double tMax) {
        return isect.occluded(ox, oy, oz, dx, dy, dz, tMin, tMax);
    }

    // ---- probe hooks: empty here; see ProbedTracer ------------------------------------------

    /** The primary ray about to be traced is the sample at image position (sx, sy). */
    void probeSample(double sx, double sy) {}

    /** A pixel of several samples starts a pass over them, each traced to within {@code tolerance} of exact. */
    void probePass(double tolerance) {}

    /** The next ray of the chain (the camera ray, then mirror rays) is o + t·d. */
    void probeRay(double ox, double oy, double oz, double dx, double dy, double dz) {}

    /**
     * The ray met {@code hit} at point x with the geometric and shading normals g and n (turned
     * to face the ray), from the outside or not, with this material; (r, g, b) = the ambient term.
     */
    void probeHit(Hit hit, double x, double y, double z, double gx, double gy, double gz, double nx, double ny, double nz,
            boolean outside, int material, double r, double g, double b) {}

    /** Light L (of {@link SceneData}) is towards the unit l from the hit point, with n·l = {@code nl}. */
    void probeLight(int light, double lx, double ly, double lz, double nl) {}

    /** The last light's diffuse term, as added to the colour. */
    void probeDiffuse(double r, double g, double b) {}

    /** The last light's specular term, as added to the colour, with n·h. */
    void probeSpecular(double nh, double r, double g, double b) {}

    /**
     * The chain is complete and {@link #chain} holds its levels; {@code cut}: it stopped
     * because the rest could no longer change what was asked ({@link MirrorChain#settled}).
     */
    void probeChain(boolean cut) {}

    /**
     * The point of the smooth surface that the last hit's curved triangle implies over its
     * hit point P = (x, y, z), into corners[9..11] (Hanika, "Hacking the Shadow Terminator",
     * Ray Tracing Gems II, ch. 4): the barycentric blend of P's projections onto the tangent
     * planes of the three corners, each projection taken only where it moves P outwards,
     *
     * <pre>
     * P' = P + Σ_i w_i · max(0, (V_i − P)·n_i) · n_i
     * </pre>
     *
     * with world corners V_i and unit world corner normals n_i, turned to the side the ray
     * came from. Over a convex patch P' lies near the surface the normals describe, about as
     * far outside the facet as the facet lies inside it; over a concave one P stays.
     * Corners, normals and P are all world space, so a non-uniform CMT or instance bends the
     * tangent planes with the mesh.
     */
    private void smoothSurface(double x, double y, double z, boolean outside) {
        final double[] n = triangleNormals, v = corners;
        s.geometry.triangleCorners(hit, v, 0);
        double side = outside ? 1 : -1;
        double mx = 0, my = 0, mz = 0; // P' − P
        for (int k = 0; k < 3; k++) {
            double nx = side * n[3 + 3 * k], ny = side * n[4 + 3 * k], nz = side * n[5 + 3 * k];
            double rise = (v[3 * k] - x) * nx + (v[3 * k + 1] - y) * ny + (v[3 * k + 2] - z) * nz;
            if (rise <= 0) continue; // P is on or above corner k's tangent plane
            double w = (k == 0 ? hit.wa : k == 1 ? hit.wb : hit.wc) * rise;
            mx += w * nx;
            my += w * ny;
            mz += w * nz;
        }
        v[9] = x + mx;
        v[10] = y + my;
        v[11] = z + mz;
    }

    /**
     * max(|o|∞, |x|∞): x = o + t·d is accurate to a few ulps of this (RTS-SPEC §5). Reference
     * mode holds it at 1 or more, the offset 1e-9·max(1, |x|) that reproduces the course's
     * pictures; precise mode does not, so that a scene scaled down (by a transform, or models
     * nested deep) is offset in proportion: with the floor, the whole 24-deep triangle cloud
     * scaled by 10⁻⁶ let 1 % of its pixels' light through its 10⁻¹⁵-sized leaves. A floor at
     * the smallest normal double keeps the offset above 0.
     */
    private double magnitude(double ox, double oy, double oz, double x, double y, double z) {
        double m = Math.max(Math.abs(ox), Math.max(Math.abs(oy), Math.abs(oz)));
        m = Math.max(m, Math.max(Math.abs(x), Math.max(Math.abs(y), Math.abs(z))));
        return Math.max(s.precise ? Double.MIN_NORMAL : 1, m);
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
}
