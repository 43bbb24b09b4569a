package rt.robust;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import rt.render.Image;
import rt.render.Mode;
import rt.scene.Scene;

/**
 * RTS-SPEC §5, no acne: a lone convex object cannot shadow itself where it faces a light
 * (the segment to the light leaves a convex body and never re-enters it), so its image
 * with shadows on must equal its image with shadows off, pixel for pixel. Every differing
 * pixel is self-shadowing acne. Checked for a sphere, an ellipsoid (sphere under a shearing
 * hx) and a flat-shaded closed mesh, at radii 0.0001..9999.9999, centred up to 9999.9999
 * from the origin, lit by a point light, a directional light and a point light just off the
 * surface, in both modes.
 */
class AcneTest {
    static final double[] RADII = {0.0001, 0.01, 1, 100, 9999.9999};
    static final double[][] CENTRES = {{0, 0, 0}, {9999.9999, 9999.9999, -9999.9999}, {-9999.9999, 0.0001, 5000}};
    static final String[] SHAPES = {"sphere", "ellipsoid", "mesh"};
    static final int SIZE = 64;

    @Test
    void noSelfShadowingInEitherMode() {
        List<String> acne = new ArrayList<>();
        long pixels = 0, acnePixels = 0, lit = 0;
        for (Mode mode : Mode.values()) {
            for (String shape : SHAPES) {
                for (double r : RADII) {
                    for (double[] c : CENTRES) {
                        for (boolean nearLight : new boolean[] {false, true}) {
                            Image on = Scenes.render(scene(shape, r, c, nearLight, true), mode, SIZE);
                            Image off = Scenes.render(scene(shape, r, c, nearLight, false), mode, SIZE);
                            int diff = 0, covered = 0;
                            for (int i = 0; i < on.rgb().length; i++) {
                                if (on.rgb()[i] != off.rgb()[i]) diff++;
                                if (off.rgb()[i] != 0) covered++;
                            }
                            assertThat(covered).as("%s r=%s is in view", shape, r).isGreaterThan(200);
                            pixels += on.rgb().length;
                            lit += covered;
                            acnePixels += diff;
                            if (diff > 0) {
                                acne.add(String.format("%s %s r=%s c=%s near-light=%s: %d acne pixels", mode, shape, r,
                                        java.util.Arrays.toString(c), nearLight, diff));
                            }
                        }
                    }
                }
            }
        }
        System.out.printf("acne: %d configurations, %d pixels (%d covered), %d acne pixels%n",
                2 * SHAPES.length * RADII.length * CENTRES.length * 2, pixels, lit, acnePixels);
        acne.forEach(System.out::println);
        assertThat(acne).isEmpty();
    }

    @Test
    void aPlaneSeenFromFarAwayAtGrazingAnglesHasNoAcne() {
        // the hit points are near the origin but computed from an eye 10^4 away, so their
        // error is set by the eye's magnitude, not theirs
        long pixels = 0;
        for (Mode mode : Mode.values()) {
            for (double h : new double[] {0.01, 1, 100, 9999.9999}) {
                for (double[] light : new double[][] {{3, 5, 0}, {-2, 0.001, 1}, {0, 9999.9999, -9999.9999}}) {
                    String text = "se d s %s 0 0.2\nvv 0 " + h + " 9999.9999 0 " + (-h) + " -9999.9999\ncc 0\n"
                            + Scenes.vv(light, new double[3]) + "pl 1 0.8\nvv 0 0 0 0.3 -1 -0.2\ndl 2 0.5\n"
                            + "dm 0.7 0.7 0.7\nsm 0.4 0.4 0.4 8\nvv 0.5 0 -0.25 0 1 0\nps 3\n";
                    Image on = Scenes.render(Scenes.read(text.replace("%s", "a")), mode, SIZE);
                    Image off = Scenes.render(Scenes.read(text.replace("%s", "x")), mode, SIZE);
                    assertThat(on.rgb()).as("%s h=%s light=%s", mode, h, java.util.Arrays.toString(light)).isEqualTo(off.rgb());
                    pixels += on.rgb().length;
                }
            }
        }
        System.out.printf("acne: far-eye grazing plane, %d pixels, 0 acne pixels%n", pixels);
    }

    /**
     * One convex object of size r at c, seen from 3r away on the side towards the origin, with
     * a point light off to one side (so the terminator crosses the image) and a directional
     * light; or, for {@code nearLight}, a point light 0.001·r off the surface.
     */
    static Scene scene(String shape, double r, double[] c, boolean nearLight, boolean shadows) {
        double[] toward = c[0] == 0 && c[1] == 0 && c[2] == 0 ? Scenes.unit(new double[] {1, 0.3, -2}) : Scenes.unit(new double[] {-c[0], -c[1], -c[2]});
        double[] side = Scenes.unit(Scenes.cross(toward, new double[] {0, 1, 0}));
        double[] eye = Scenes.add(c, 3 * r, toward);
        double[] view = {c[0] - eye[0], c[1] - eye[1], c[2] - eye[2]};
        double[] light = nearLight
                ? Scenes.add(c, 1.001 * r, Scenes.unit(Scenes.add(toward, 0.8, side)))
                : Scenes.add(c, 4 * r, Scenes.unit(Scenes.add(toward, 1.5, side)));
        double[] sun = Scenes.unit(new double[] {-toward[0] + side[0] - 0.3, -toward[1] + side[1] - 0.6, -toward[2] + side[2]});
        StringBuilder sb = new StringBuilder();
        sb.append("se d s ").append(shadows ? "a" : "x").append(" 0 0.3\n");
        sb.append(Scenes.vv(eye, view)).append("cc 0\n");
        sb.append(Scenes.vv(light, new double[3])).append("pl 1 0.7\n");
        sb.append(Scenes.vv(new double[3], sun)).append("dl 2 0.4\n");
        sb.append("am 0.2 0.2 0.2\ndm 0.8 0.7 0.6\nsm 0.5 0.5 0.5 16\n");
        switch (shape) {
            case "sphere" -> sb.append(Scenes.vv(c, new double[] {r, 0, 0})).append("ss 3\n");
            case "ellipsoid" -> {
                // centred at c: x scaled by r, y by 0.6r with a shear, z by 0.35r, then turned
                sb.append("tx ").append(c[0]).append(' ').append(c[1]).append(' ').append(c[2]).append('\n');
                sb.append("rx 20 35 -50\n");
                sb.append("hx ").append(r).append(" 0 0 0 ").append(0.2 * r).append(' ').append(0.6 * r)
                        .append(" 0 0 0 0 ").append(0.35 * r).append(" 0\n");
                sb.append(Scenes.vv(new double[3], new double[] {0, 1, 0})).append("ss 3\nix\n");
            }
            default -> sb.append(Meshes.rts(Meshes.icosphere(2), r, c[0], c[1], c[2], 3, false));
        }
        return Scenes.read(sb.toString());
    }
}
