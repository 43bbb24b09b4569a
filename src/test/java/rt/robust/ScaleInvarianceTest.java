package rt.robust;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import rt.render.Image;
import rt.render.Mode;
import rt.scene.Scene;

/**
 * Precise mode is scale-free (RTS-SPEC §3, §5: offsets scale with the hit point, never a
 * fixed epsilon): one scene — a mirror sphere resting on a plane, a point light, mirror
 * depth 2, so shadow rays, mirror rays and the contact all matter — rendered at size r
 * and moved to c must give the picture it gives at r = 1 at the origin. A pixel counts as
 * different when a channel differs by more than 2 levels (the camera frame and the pixel
 * rays round differently at other coordinates).
 */
class ScaleInvarianceTest {
    static final int SIZE = 96;
    static final double[] RADII = {0.0001, 0.01, 100, 9999.9999};
    static final double[][] CENTRES = {{0, 0, 0}, {9999.9999, -9999.9999, 9999.9999}, {-5000.5, 9999.9999, -9999.9999}};

    static Scene scene(double r, double[] c) {
        double[] eye = at(r, c, 1.2, 0.15, 2.2);
        StringBuilder sb = new StringBuilder("se d s a 2 0.4\n");
        sb.append(Scenes.vv(eye, new double[] {-1.2 * r, -0.15 * r, -2.2 * r})).append("cc 0\n");
        sb.append(Scenes.vv(at(r, c, -3, 6, 4), new double[3])).append("pl 1 0.9\n");
        sb.append("am 0.05 0.05 0.05\ndm 0.1 0.1 0.1\nsm 0.9 0.9 0.9 64\n");
        sb.append(Scenes.vv(at(r, c, 0, 1, 0), new double[] {r, 0, 0})).append("ss 2\n");
        sb.append("am 0.2 0.1 0.1\ndm 0.8 0.3 0.2\nsm 0 0 0 1\n");
        sb.append(Scenes.vv(c, new double[] {0, 1, 0})).append("ps 3\n");
        return Scenes.read(sb.toString());
    }

    private static double[] at(double r, double[] c, double x, double y, double z) {
        return new double[] {c[0] + r * x, c[1] + r * y, c[2] + r * z};
    }

    static int differing(Image a, Image b) {
        int n = 0;
        for (int i = 0; i < a.rgb().length; i++) {
            int p = a.rgb()[i], q = b.rgb()[i];
            for (int s = 0; s <= 16; s += 8) {
                if (Math.abs((p >> s & 0xff) - (q >> s & 0xff)) > 2) {
                    n++;
                    break;
                }
            }
        }
        return n;
    }

    @Test
    void preciseModeGivesTheSamePictureAtEveryScaleAndPlace() {
        List<String> report = new ArrayList<>();
        long total = 0;
        for (Mode mode : Mode.values()) {
            Image unit = Scenes.render(scene(1, new double[3]), mode, SIZE);
            for (double r : RADII) {
                for (double[] c : CENTRES) {
                    int d = differing(unit, Scenes.render(scene(r, c), mode, SIZE));
                    report.add(String.format("%s r=%s c=%s: %d pixels differ from r=1 at the origin", mode, r,
                            java.util.Arrays.toString(c), d));
                    if (mode == Mode.PRECISE) total += d;
                }
            }
        }
        report.forEach(System.out::println);
        assertThat(total).as("pixels of precise-mode renders that depend on scale or place").isZero();
    }

    /**
     * Below the radii the format's four decimals can write: numbers in exponent form, or a
     * transform (models nested deep scale their leaves by the product of their transforms).
     * Precise mode's offset follows the scene down; reference mode's stops at 2^-40, the
     * course's rule, so it is not asserted there.
     */
    @Test
    void preciseModeGivesTheSamePictureFarBelowTheFormatsSmallestRadius() {
        Image unit = Scenes.render(scene(1, new double[3]), Mode.PRECISE, SIZE);
        for (double r : new double[] {1e-9, 1e-40, 1e-90}) {
            assertThat(differing(unit, Scenes.render(scene(r, new double[3]), Mode.PRECISE, SIZE)))
                    .as("pixels that differ at r = %s", r).isZero();
            double[] c = {3 * r, -2 * r, r};
            assertThat(differing(unit, Scenes.render(scene(r, c), Mode.PRECISE, SIZE)))
                    .as("pixels that differ at r = %s, moved by a few r", r).isZero();
        }
    }
}
