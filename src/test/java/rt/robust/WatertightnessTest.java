package rt.robust;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;
import rt.accel.Hit;
import rt.accel.Intersector;
import rt.accel.SceneGeometry;
import rt.parse.SceneReader;

/**
 * RTS-SPEC §5: a ray through an edge or vertex of a closed mesh hits one of the triangles
 * that meet there. Rays are aimed at the exact world corners of every triangle and at points
 * on its edges, from outside and from inside closed convex meshes, at scales 1e-3..1e4 and
 * offsets up to 9999.9999. A convex mesh makes the expected answer exact: the ray from an
 * interior point q through a surface point p crosses the surface at p only, so the first hit
 * along o + t(p − o) must be at t = 1; a ray that slips through an edge either misses
 * everything (from inside) or hits the far side at t > 1.25 (from outside).
 */
class WatertightnessTest {
    static final double[] SCALES = {1e-3, 0.1, 1, 100, 1e4};
    static final double[][] OFFSETS = {{0, 0, 0}, {9999.9999, -9999.9999, 9999.9999}, {-1234.5678, 9999.9999, 0.0001}};
    /** Rays per target point from outside, and as many from inside. */
    static final int RAYS_PER_SIDE = 2;

    record Tally(long rays, long leaks, long wrongT) {
        Tally plus(Tally o) { return new Tally(rays + o.rays, leaks + o.leaks, wrongT + o.wrongT); }
    }

    @Test
    void noRayThroughAnEdgeOrVertexOfAClosedMeshPassesThrough() {
        Tally total = new Tally(0, 0, 0);
        Meshes.Mesh[] meshes = {Meshes.icosphere(3), Meshes.uvSphere(16, 32)};
        SplittableRandom rnd = new SplittableRandom(20261213);
        for (Meshes.Mesh m : meshes) {
            for (double s : SCALES) {
                for (double[] c : OFFSETS) {
                    Tally t = fire(m, s, c, false, rnd);
                    assertThat(t.leaks()).as("leaks for scale %s at %s", s, java.util.Arrays.toString(c)).isZero();
                    total = total.plus(t);
                }
            }
        }
        // and once under a rotating, shearing CMT, so corners come out of a transform
        total = total.plus(fire(meshes[0], 3.7, new double[] {9999.9999, 5000, -9999.9999}, true, rnd));
        System.out.printf("watertightness: %d ray queries (nearest and occluded) at edges and vertices, %d leaks, %d off-target hits%n",
                total.rays(), total.leaks(), total.wrongT());
        assertThat(total.rays()).isGreaterThanOrEqualTo(1_000_000);
        assertThat(total.leaks()).isZero();
        assertThat(total.wrongT()).isZero();
    }

    private static Tally fire(Meshes.Mesh m, double scale, double[] c, boolean transformed, SplittableRandom rnd) {
        String text = Meshes.rts(m, transformed ? 1 : scale, transformed ? 0 : c[0], transformed ? 0 : c[1],
                transformed ? 0 : c[2], 0, false);
        if (transformed) {
            text = "tx " + c[0] + " " + c[1] + " " + c[2] + "\nrx 17 -31 73\nhx " + scale + " 0.3 0 0 0 " + scale
                    + " 0 0 0 0.2 " + scale + " 0\n" + text;
        }
        var read = SceneReader.read(text);
        assertThat(read.diagnostics()).isEmpty();
        SceneGeometry g = SceneGeometry.of(read.scene());
        assertThat(g.triangleCount()).isEqualTo(m.triangleCount());
        Intersector isect = new Intersector(g, Intersector.accelerate(g));
        Hit hit = new Hit();
        double[] p = g.worldTriangleCorners();
        // the mesh's centre and size in world space, from its corners
        double mx = 0, my = 0, mz = 0;
        for (int i = 0; i < p.length; i += 3) {
            mx += p[i];
            my += p[i + 1];
            mz += p[i + 2];
        }
        int corners = p.length / 3;
        mx /= corners;
        my /= corners;
        mz /= corners;
        double radius = 0;
        for (int i = 0; i < p.length; i += 3) radius = Math.max(radius, Math.sqrt(sq(p[i] - mx) + sq(p[i + 1] - my) + sq(p[i + 2] - mz)));
        long rays = 0, leaks = 0, wrong = 0;
        double[] target = new double[3];
        for (int tri = 0; tri < g.triangleCount(); tri++) {
            int o = 9 * tri;
            for (int k = 0; k < 9; k++) {
                if (k < 3) { // a corner, exactly
                    System.arraycopy(p, o + 3 * k, target, 0, 3);
                } else { // a point on edge (k mod 3): its midpoint, or a random point on it
                    int a = o + 3 * (k % 3), b = o + 3 * ((k + 1) % 3);
                    double f = k < 6 ? 0.5 : rnd.nextDouble();
                    for (int i = 0; i < 3; i++) target[i] = p[a + i] + f * (p[b + i] - p[a + i]);
                }
                for (int r = 0; r < RAYS_PER_SIDE; r++) {
                    // an interior point q, well inside (the mesh's inradius is > 0.9 of its radius)
                    double qx, qy, qz;
                    do {
                        qx = rnd.nextDouble(-1, 1);
                        qy = rnd.nextDouble(-1, 1);
                        qz = rnd.nextDouble(-1, 1);
                    } while (qx * qx + qy * qy + qz * qz > 1);
                    qx = mx + 0.5 * radius * qx;
                    qy = my + 0.5 * radius * qy;
                    qz = mz + 0.5 * radius * qz;
                    // from inside: q towards the target, leaving through it at t = 1
                    double dx = target[0] - qx, dy = target[1] - qy, dz = target[2] - qz;
                    rays += 2;
                    int verdict = verdict(isect.nearest(qx, qy, qz, dx, dy, dz, 0, Double.POSITIVE_INFINITY, hit), hit.t);
                    if (!isect.occluded(qx, qy, qz, dx, dy, dz, 0, 1 + 1e-6)) leaks++;
                    // from outside: beyond the target on the line from q, back through it
                    double len = Math.sqrt(dx * dx + dy * dy + dz * dz), reach = 2 * radius / len;
                    double ox = target[0] + reach * dx, oy = target[1] + reach * dy, oz = target[2] + reach * dz;
                    int verdict2 = verdict(isect.nearest(ox, oy, oz, target[0] - ox, target[1] - oy, target[2] - oz, 0,
                            Double.POSITIVE_INFINITY, hit), hit.t);
                    rays++;
                    for (int v : new int[] {verdict, verdict2}) {
                        if (v == LEAK) leaks++;
                        if (v == WRONG) wrong++;
                    }
                }
            }
        }
        return new Tally(rays, leaks, wrong);
    }

    static final int OK = 0, LEAK = 1, WRONG = 2;

    /** The first hit must be the target itself, at t = 1 up to rounding. */
    private static int verdict(boolean found, double t) {
        if (!found || t > 1 + 1e-6) return LEAK;
        return t < 1 - 1e-6 ? WRONG : OK;
    }

    private static double sq(double v) { return v * v; }
}
