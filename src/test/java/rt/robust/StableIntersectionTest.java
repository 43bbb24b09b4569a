package rt.robust;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;
import rt.accel.Hit;
import rt.accel.Intersector;
import rt.accel.SceneGeometry;
import rt.parse.SceneReader;
import rt.render.ColourProbe;
import rt.render.Image;
import rt.render.Mode;
import rt.scene.Camera;
import rt.scene.Scene;

/**
 * RTS-SPEC §5 at the format's extremes: tiny spheres far from the origin, planes seen at
 * grazing angles, and rays parallel to planes and triangles. Each image is rendered with
 * ambient light only (a hit is white, a miss black) and compared with the analytic set of
 * pixels whose ray meets the surface; pixels within a relative 1e-6 of the silhouette are
 * not judged.
 */
class StableIntersectionTest {
    static final int SIZE = 64;
    static final String FLAT_WHITE = "se x x x 0 1\nam 1 1 1\n";

    @Test
    void aTinySphereFarFromTheOriginCoversExactlyItsProjection() {
        double r = 0.0001;
        long judged = 0;
        for (double[] c : new double[][] {{9999.9999, -9999.9999, 9999.9999}, {-9999.9999, 9999.9999, -0.0001}, {0.0001, 0.0001, -9999.9999}}) {
            for (double[] dir : new double[][] {{0, 0, -1}, {0.3, -0.5, 0.8}, {-1, 0.01, 0}}) {
                double[] u = Scenes.unit(dir);
                double[] eye = Scenes.add(c, -3.1 * r, u);
                Scene s = Scenes.read(FLAT_WHITE + Scenes.vv(eye, u) + "cc 0\n" + Scenes.vv(c, new double[] {r, 0, 0}) + "ss 1\n");
                judged += compareSphereMask(s, Scenes.render(s, Mode.REFERENCE, SIZE), c, r);
                judged += compareSphereMask(s, Scenes.render(s, Mode.PRECISE, SIZE), c, r);
            }
        }
        System.out.printf("tiny far sphere: %d pixels judged against the analytic projection, all right%n", judged);
    }

    /** Checks every pixel against |(c − e) × d| < r·|d|; returns how many were judged. */
    private static int compareSphereMask(Scene s, Image img, double[] c, double r) {
        Camera cam = s.camera();
        double[] m = {c[0] - cam.eye().x(), c[1] - cam.eye().y(), c[2] - cam.eye().z()}; // exact: Sterbenz
        int judged = 0, covered = 0;
        for (int y = 0; y < SIZE; y++) {
            for (int x = 0; x < SIZE; x++) {
                double[] d = Scenes.pixelDirection(cam, x, y, SIZE, SIZE);
                double[] k = Scenes.cross(m, d);
                double ratio = Math.sqrt(Scenes.dot(k, k) / Scenes.dot(d, d)) / r;
                if (Math.abs(ratio - 1) < 1e-6) continue;
                boolean hit = ratio < 1;
                judged++;
                if (hit) covered++;
                assertThat(img.get(x, y)).as("pixel (%d, %d), distance/r = %s", x, y, ratio).isEqualTo(hit ? 0xffffff : 0);
            }
        }
        assertThat(covered).isGreaterThan(100);
        return judged;
    }

    @Test
    void aTinySphere9999AwayLightsExactlyThePixelWhoseRayPassesThroughIt() {
        int[][] pixels = {{32, 32}, {10, 20}, {63, 0}, {47, 51}};
        for (double[] eye : new double[][] {{0, 0, 0}, {9999.9999, 0.0001, -9999.9999}}) {
            for (int[] p : pixels) {
                Camera cam = Camera.DEFAULT;
                double[] d = Scenes.unit(Scenes.pixelDirection(cam, p[0], p[1], SIZE, SIZE));
                double[] c = Scenes.add(eye, 9999, d);
                Scene s = Scenes.read(FLAT_WHITE + Scenes.vv(eye, new double[] {0, 0, -1}) + "cc 0\n"
                        + Scenes.vv(c, new double[] {0, 0.0001, 0}) + "ss 1\n");
                Image img = Scenes.render(s, Mode.PRECISE, SIZE);
                for (int y = 0; y < SIZE; y++) {
                    for (int x = 0; x < SIZE; x++) {
                        assertThat(img.get(x, y)).as("pixel (%d, %d) for a sphere on pixel (%d, %d)", x, y, p[0], p[1])
                                .isEqualTo(x == p[0] && y == p[1] ? 0xffffff : 0);
                    }
                }
            }
        }
    }

    @Test
    void planesAtGrazingAnglesAreHitByExactlyTheRaysGoingTowardsThem() {
        SplittableRandom rnd = new SplittableRandom(7);
        long judged = 0;
        for (double h : new double[] {0.0001, 0.01, 1, 9999.9999}) {
            for (int k = 0; k < 6; k++) {
                double[] n = k == 0 ? new double[] {0, 1, 0} : Scenes.unit(new double[] {rnd.nextDouble(-1, 1), rnd.nextDouble(-1, 1), rnd.nextDouble(-1, 1)});
                double[] q = {rnd.nextDouble(-9999.9999, 9999.9999), rnd.nextDouble(-9999.9999, 9999.9999), rnd.nextDouble(-9999.9999, 9999.9999)};
                // look along the plane (the horizon crosses the middle of the image), tilted a little for k > 1
                double[] along = Scenes.unit(Scenes.cross(n, new double[] {0.3, 0.2, -1}));
                double[] view = k > 1 ? Scenes.add(along, rnd.nextDouble(-0.05, 0.05), n) : along;
                double[] eye = Scenes.add(q, h, n);
                Scene s = Scenes.read(FLAT_WHITE + Scenes.vv(eye, view) + "cc 0\n" + Scenes.vv(q, n) + "ps 1\n");
                Camera cam = s.camera();
                double[] pn = Scenes.unit(n);
                for (Mode mode : Mode.values()) {
                    Image img = Scenes.render(s, mode, SIZE);
                    double height = (cam.eye().x() - q[0]) * pn[0] + (cam.eye().y() - q[1]) * pn[1] + (cam.eye().z() - q[2]) * pn[2];
                    for (int y = 0; y < SIZE; y++) {
                        for (int x = 0; x < SIZE; x++) {
                            double[] d = Scenes.pixelDirection(cam, x, y, SIZE, SIZE);
                            double dn = Scenes.dot(d, pn) / Math.sqrt(Scenes.dot(d, d));
                            if (Math.abs(dn) < 1e-9) continue; // parallel within rounding: either answer is right
                            judged++;
                            boolean hit = dn * height < 0;
                            assertThat(img.get(x, y)).as("h=%s n=%s pixel (%d, %d)", h, java.util.Arrays.toString(n), x, y)
                                    .isEqualTo(hit ? 0xffffff : 0);
                        }
                    }
                    assertThat(ColourProbe.probe(s, mode, SIZE, SIZE).clean()).isTrue();
                }
            }
        }
        System.out.printf("grazing planes: %d pixels judged, all right%n", judged);
    }

    @Test
    void theHorizonRowOfAHorizontalPlaneIsParallelAndMisses() {
        // pixel row H/2 has p_y = 0 exactly: its rays are parallel to the plane y = −1
        Scene s = Scenes.read(FLAT_WHITE + "vv 0 -1 0 0 1 0\nps 0\n");
        Image img = Scenes.render(s, Mode.REFERENCE, SIZE);
        for (int x = 0; x < SIZE; x++) {
            assertThat(img.get(x, SIZE / 2)).isZero();
            assertThat(img.get(x, SIZE / 2 + 1)).isEqualTo(0xffffff);
            assertThat(img.get(x, SIZE / 2 - 1)).isZero();
        }
    }

    @Test
    void raysParallelToAPlaneOrATriangleMissWithoutNaN() {
        String text = "vv 0 0 0 0 0 1\nps 0\n" + "vv -1 -1 5 0 0 0\nvv 1 -1 5 0 0 0\nvv 0 1 5 0 0 0\nts 1 2 3\n"
                + "vv 9999.9999 9999.9999 9999.9999 0 0 0\nvv 9999.9998 9999.9999 9999.9999 0 0 0\nvv 9999.9999 9999.9998 9999.9999 0 0 0\nts 4 5 6\n";
        var read = SceneReader.read(text);
        assertThat(read.diagnostics()).isEmpty();
        SceneGeometry g = SceneGeometry.of(read.scene());
        Intersector isect = new Intersector(g, Intersector.accelerate(g));
        Hit hit = new Hit();
        double[][] rays = {
            {0, 0, 0, 1, 0, 0}, {0, 0, 0, 0, 1, 0}, {5, 5, 0, -1, -1, 0}, // in the plane z = 0
            {-3, 0, 5, 1, 0, 0}, {0, 0, 5, 1, 0.5, 0}, {0, -1, 5, 1, 0, 0}, // in the triangle's plane, through it and along an edge
            {0, 0, 2, 1, 1e-300, 0}, {0, 0, 2, 1, 0, 0}, // above the plane, parallel
            {9999.9, 9999.9999, 9999.9999, 1, 0, 0}, {9999.9999, 9999.9, 9999.9999, 0, 1, 0}, // in the far triangle's plane
        };
        for (double[] r : rays) {
            boolean found = isect.nearest(r[0], r[1], r[2], r[3], r[4], r[5], 0, Double.POSITIVE_INFINITY, hit);
            assertThat(found).as("ray %s", java.util.Arrays.toString(r)).isFalse();
            assertThat(isect.occluded(r[0], r[1], r[2], r[3], r[4], r[5], 0, Double.POSITIVE_INFINITY)).isFalse();
        }
        // and one that does hit, so the set-up is live
        assertThat(isect.nearest(0, 0, 2, 0, 0, 1, 0, Double.POSITIVE_INFINITY, hit)).isTrue();
        assertThat(hit.t).isEqualTo(3.0);
        assertThat(isect.nearest(0, 0, 2, 0, 0, -1, 0, Double.POSITIVE_INFINITY, hit)).isTrue();
        assertThat(hit.t).isEqualTo(2.0);
    }
}
