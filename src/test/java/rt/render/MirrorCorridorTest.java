package rt.render;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import rt.parse.ReadResult;
import rt.parse.SceneReader;
import rt.scene.Scene;

/**
 * RTS-SPEC §5, "mirror recursion goes to depth m": two facing mirrors, the planes z = −1
 * and z = +1, with the camera between them looking down the corridor of their reflections
 * towards its vanishing point, a point light between them and mirror depth 1000. Every
 * pixel is checked against a model of the same corridor written here independently: the
 * rays meet the planes analytically and the colour is the spec's recursion to depth m,
 * evaluated recursively (no early stop). A stop at 64 bounces, as rt made before, is
 * 200 levels off at the vanishing point.
 */
class MirrorCorridorTest {
    static final int SIZE = 32, DEPTH = 1000;
    static final double AMBIENT = 0.0003, LIGHT_X = 0.4, LIGHT_Y = 0.25, LIGHT_Z = 0;
    static final double[] DIFFUSE = {0.0006, 0.0004, 0.0002};

    static String scene(double ks) {
        return """
                se d x a %d 1
                am %s %s %s
                dm %s %s %s
                sm %s %s %s 8
                vv 0 0 -1 0 0 1
                ps 0
                vv 0 0 1 0 0 -1
                ps 1
                vv %s %s %s 0 0 0
                pl 2 1
                """.formatted(DEPTH, AMBIENT, AMBIENT, AMBIENT, DIFFUSE[0], DIFFUSE[1], DIFFUSE[2], ks, ks, ks,
                LIGHT_X, LIGHT_Y, LIGHT_Z);
    }

    /**
     * The colour of channel c along o + t·d at recursion depth {@code depth}: the next plane
     * it meets, k_a·I + k_d·I_L·max(0, n·l) there (the light is between the planes, so nothing
     * shadows it), plus k_s times the reflection (d_z negated) while depth < m, clamped.
     */
    static double model(double ox, double oy, double oz, double dx, double dy, double dz, int depth, int maxDepth,
            double ks, int c) {
        double planeZ = dz < 0 ? -1 : 1, nz = -planeZ; // the plane ahead, and its normal towards the ray
        double t = (planeZ - oz) / dz;
        double x = ox + t * dx, y = oy + t * dy, z = planeZ;
        double lx = LIGHT_X - x, ly = LIGHT_Y - y, lz = LIGHT_Z - z;
        double nl = nz * lz / Math.sqrt(lx * lx + ly * ly + lz * lz);
        double colour = AMBIENT + DIFFUSE[c] * Math.max(0, nl);
        if (depth < maxDepth) colour += ks * model(x, y, z, dx, dy, -dz, depth + 1, maxDepth, ks, c);
        return Math.min(1, Math.max(0, colour));
    }

    /** The model's colour of pixel (px, py) to depth maxDepth, by the camera mapping of RTS-SPEC §2 (eye at the origin, looking down −z). */
    static double modelPixel(int px, int py, int maxDepth, double ks, int c) {
        double dx = (double) px / SIZE - 0.5, dy = -((double) SIZE / SIZE) * ((double) py / SIZE - 0.5);
        return model(0, 0, 0, dx, dy, -Math.sqrt(3) / 2, 0, maxDepth, ks, c);
    }

    /** Whether 255·v lies within 10⁻⁶ of a rounding boundary, where the model's own rounding could decide the byte. */
    static boolean nearBoundary(double v) {
        double f = 255 * v + 0.5;
        return Math.abs(f - Math.rint(f)) < 1e-6;
    }

    @ParameterizedTest(name = "k_s = {0}, {1} mode")
    @CsvSource({"1, REFERENCE", "1, PRECISE", "0.995, REFERENCE", "0.99, PRECISE"})
    void everyPixelIsTheRecursionToDepthM(double ks, Mode mode) {
        ReadResult read = SceneReader.read(scene(ks));
        assertThat(read.diagnostics()).isEmpty();
        Scene s = read.scene();
        Renderer renderer = new Renderer(s, new RenderOptions(SIZE, SIZE, 1, mode, 2));
        Image image = renderer.render(s.camera());
        int checked = 0, ambiguous = 0;
        for (int y = 0; y < SIZE; y++) {
            for (int x = 0; x < SIZE; x++) {
                for (int c = 0; c < 3; c++) {
                    double v = modelPixel(x, y, DEPTH, ks, c);
                    if (nearBoundary(v)) {
                        ambiguous++;
                        continue;
                    }
                    int got = (image.get(x, y) >> (16 - 8 * c)) & 0xFF;
                    assertThat(got).as("pixel (%d, %d) channel %d: model %.9f", x, y, c, 255 * v).isEqualTo(Image.level(v));
                    checked++;
                }
            }
        }
        assertThat(ambiguous).isLessThan(checked / 1000);
        // the vanishing point is the centre pixel: its ray runs along the axis, bouncing for ever
        int deep = Image.level(modelPixel(SIZE / 2, SIZE / 2, DEPTH, ks, 0));
        int shallow = Image.level(modelPixel(SIZE / 2, SIZE / 2, 64, ks, 0));
        System.out.printf("mirror corridor, k_s = %s, %s: %d channels checked (%d within 1e-6 of rounding), "
                + "vanishing point red %d (depth 64: %d); %d mirror rays%n", ks, mode, checked, ambiguous, deep, shallow,
                renderer.lastStats().reflection());
        assertThat(deep - shallow).as("the test's teeth: depth 64 is far off").isGreaterThan(ks == 1 ? 150 : 5);
        if (ks <= 0.99) {
            // some chains stop once the rest cannot change a byte, before m
            assertThat(renderer.lastStats().reflection()).isLessThan((long) SIZE * SIZE * DEPTH * 9 / 10);
        }
    }
}
