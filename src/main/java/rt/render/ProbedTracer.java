package rt.render;

import java.util.ArrayList;
import java.util.List;
import rt.accel.Hit;
import rt.math.Vec3;

/**
 * A {@link Tracer} whose hooks report to a {@link ShadingProbe}: the same shading code, so
 * the probe sees exactly what the render computes. Only a process whose probes are on
 * ({@link Renderer#enableProbes}) can make one.
 */
final class ProbedTracer extends Tracer {
    /** At most this many surfaces reported as left out by a shadow ray's tMin. */
    static final int MAX_EXCLUDED = 8;

    private final ShadingProbe probe;
    /** Rays of the current chain reported so far (one more than its levels when the last ray missed). */
    private int rays;

    ProbedTracer(SceneData s, ShadingProbe probe) {
        super(s);
        if (!PROBES) {
            throw new IllegalStateException("the probes are compiled out of this process: call Renderer.enableProbes()"
                    + " before the first render (or run with -D" + Renderer.PROBES_PROPERTY + "=true)");
        }
        this.probe = probe;
    }

    @Override void probeSample(double sx, double sy) { probe.sample(sx, sy); }

    @Override void probePass(double tolerance) { probe.pass(tolerance); }

    @Override void probeRay(double ox, double oy, double oz, double dx, double dy, double dz) {
        int depth = chain.levels();
        double weight = 1; // the product of the largest k_s channel of the mirrors above
        for (int k = 0; k < depth; k++) weight *= Math.max(chain.mirror(k, 0), Math.max(chain.mirror(k, 1), chain.mirror(k, 2)));
        rays++;
        probe.ray(depth, weight, new Vec3(ox, oy, oz), new Vec3(dx, dy, dz));
    }

    @Override void probeHit(Hit hit, double x, double y, double z, double gx, double gy, double gz,
            double nx, double ny, double nz, boolean outside, int material, double r, double g, double b) {
        probe.hit(hit.copy(), new Vec3(x, y, z), new Vec3(gx, gy, gz), new Vec3(nx, ny, nz), outside, material, new Vec3(r, g, b));
    }

    @Override void probeLight(int light, double lx, double ly, double lz, double nl) {
        probe.light(s.lightSource[light], new Vec3(lx, ly, lz), nl);
    }

    /** The shadow ray o + t·d, t in (tMin, tMax), towards the last light: the render's verdict, reported with its occluder. */
    @Override boolean occluded(double ox, double oy, double oz, double dx, double dy, double dz, double tMin, double tMax) {
        boolean occluded = super.occluded(ox, oy, oz, dx, dy, dz, tMin, tMax);
        // The same intersector, so the same sphere is skipped as for the verdict itself; the
        // shading code reads neither its ray nor the hit record after a shadow ray.
        Hit occluder = new Hit();
        if (!isect.nearest(ox, oy, oz, dx, dy, dz, tMin, tMax, occluder)) occluder = null;
        List<Hit> excluded = new ArrayList<>();
        for (double from = 0; tMin > 0 && excluded.size() < MAX_EXCLUDED; ) {
            Hit h = new Hit();
            if (!isect.nearest(ox, oy, oz, dx, dy, dz, from, Math.nextUp(tMin), h)) break;
            excluded.add(h);
            from = h.t;
        }
        probe.shadowRay(new Vec3(ox, oy, oz), new Vec3(dx, dy, dz), tMin, tMax, occluded, occluder, excluded);
        return occluded;
    }

    @Override void probeDiffuse(double r, double g, double b) { probe.diffuse(new Vec3(r, g, b)); }

    @Override void probeSpecular(double nh, double r, double g, double b) { probe.specular(nh, new Vec3(r, g, b)); }

    /** Closes the chain's rays, innermost first, with the colours the chain evaluated. */
    @Override void probeChain(boolean cut) {
        int levels = chain.levels();
        boolean missed = rays > levels;
        rays = 0;
        ShadingProbe.Stop why = missed ? ShadingProbe.Stop.MISS
                : cut ? ShadingProbe.Stop.SETTLED
                : levels - 1 == s.maxDepth ? ShadingProbe.Stop.DEPTH
                : ShadingProbe.Stop.NOT_A_MIRROR;
        probe.stopped(why, cut ? new Vec3(chain.spread(0), chain.spread(1), chain.spread(2)) : Vec3.ZERO);
        if (missed) probe.colour(Vec3.ZERO, Vec3.ZERO);
        double[] sums = new double[3 * levels], colours = new double[3 * levels];
        chain.levelColours(sums, colours);
        for (int k = levels - 1; k >= 0; k--) {
            probe.colour(new Vec3(sums[3 * k], sums[3 * k + 1], sums[3 * k + 2]),
                    new Vec3(colours[3 * k], colours[3 * k + 1], colours[3 * k + 2]));
        }
    }
}
