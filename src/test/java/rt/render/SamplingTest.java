package rt.render;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;
import rt.parse.SceneReader;
import rt.scene.Scene;

/** Uniform and adaptive anti-aliasing: the reference at 1 spp, exact averages at an edge, thread independence. */
class SamplingTest {
    /** Three shiny spheres over a mirror plane, seen from above at an angle: edges, highlights and reflections. */
    static final String SPHERES = """
            se d s a 3 0.5
            vv 0 6 20 0 -0.3 -1
            cc 0
            vv -10 20 20 0 0 0
            pl 1 0.8
            am 0.3 0 0
            dm 0.5 0.1 0.1
            sm 0.5 0.5 0.5 64
            vv -3 1 0 1.5 0 0
            ss 3
            am 0 0.3 0
            vv 0 1 -2 1 0 0
            ss 4
            am 0.1 0.1 0.3
            vv 3 1 0 0.5 0 0
            ss 5
            am 0.3 0.3 0.3
            dm 0.4 0.4 0.4
            sm 0.3 0.3 0.3 8
            vv 0 0 0 0 1 0
            ps 6
            """;

    static Scene scene(String text) { return SceneReader.read(text).scene(); }

    static Image render(Scene s, RenderOptions o) { return new Renderer(s, o).render(s.camera()); }

    static RenderOptions opts(int w, int h, int spp, int threads) { return new RenderOptions(w, h, spp, Mode.REFERENCE, threads); }

    /** An ambient-only white flat triangle at z = −1 covering image positions x < e of a W-wide image (default camera). */
    static String edge(double e, int w) {
        double x = (e / w - 0.5) * 2 / Math.sqrt(3);
        return "se x x x 0 1\nam 1 1 1\nvv " + x + " -10 -1 0 0 0\nvv " + x + " 10 -1 0 0 0\nvv -20 0 -1 0 0 0\nts 0 1 2\n";
    }

    @Test
    void oneSampleIsTheRayThroughTheIntegerPixelPosition() {
        Scene s = scene(SPHERES);
        int w = 24, h = 16;
        Image img = render(s, opts(w, h, 1, 2));
        // the spec's mapping (RTS-SPEC §2), worked out here independently of the renderer's sampler
        Tracer tracer = new Tracer(new SceneData(s, Mode.REFERENCE));
        var c = s.camera();
        double[] colour = new double[3];
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                double px = (double) x / w - 0.5, py = -((double) h / w) * ((double) y / h - 0.5), pz = -Math.sqrt(3) / 2;
                var d = c.u().times(px).plus(c.v().times(py)).plus(c.w().times(pz));
                tracer.tracePrimary(c.eye().x(), c.eye().y(), c.eye().z(), d.x(), d.y(), d.z(), colour);
                int expected = (Image.level(colour[0]) << 16) | (Image.level(colour[1]) << 8) | Image.level(colour[2]);
                assertThat(img.get(x, y)).as("pixel (%d, %d)", x, y).isEqualTo(expected);
            }
        }
    }

    @Test
    void uniformSamplesAreTheSameForAnyThreadCount() {
        Scene s = scene(SPHERES);
        Image one = render(s, opts(70, 40, 9, 1)), three = render(s, opts(70, 40, 9, 3));
        assertThat(three.rgb()).isEqualTo(one.rgb());
        assertThat(one.rgb()).isNotEqualTo(render(s, opts(70, 40, 1, 1)).rgb());
    }

    @Test
    void uniformSixteenSamplesAverageAnEdgeExactly() {
        // the edge at image x = 0.75 covers the first quarter of pixel 1, i.e. one column of the 4×4 grid
        Image img = render(scene(edge(0.75, 4)), opts(4, 4, 16, 1));
        for (int y = 0; y < 4; y++) {
            assertThat(img.get(0, y)).isEqualTo(0xFFFFFF);
            assertThat(img.get(1, y)).isEqualTo(0x404040); // 4/16 of 255 = 63.75 → 64
            assertThat(img.get(2, y)).isEqualTo(0);
        }
    }

    @Test
    void adaptiveStratifiesLikeUniformAtAnEdge() {
        // the pixel point of pixel 1 misses the triangle, its contrast with pixel 0 refines it to 16 samples
        Image img = render(scene(edge(0.75, 4)), opts(4, 4, 16, 1).withAdaptive(2));
        for (int y = 0; y < 4; y++) {
            assertThat(img.get(0, y)).isEqualTo(0xFFFFFF);
            assertThat(img.get(1, y)).isEqualTo(0x404040);
            assertThat(img.get(3, y)).isEqualTo(0);
        }
    }

    @Test
    void adaptiveWithNothingAboveTheThresholdIsTheReference() {
        Scene s = scene(SPHERES);
        assertThat(render(s, opts(48, 32, 64, 2).withAdaptive(255)).rgb()).isEqualTo(render(s, opts(48, 32, 1, 2)).rgb());
    }

    @Test
    void adaptiveIsTheSameForAnyThreadCountAndRefinesOnlySomePixels() {
        Scene s = scene(SPHERES);
        RenderOptions o = opts(96, 64, 64, 1).withAdaptive(2);
        Renderer r1 = new Renderer(s, o);
        Image one = r1.render(s.camera());
        Image three = render(s, o.withThreads(3));
        assertThat(three.rgb()).isEqualTo(one.rgb());
        long primary = r1.lastStats().primary(), pixels = 96 * 64;
        assertThat(primary).isGreaterThan(pixels).isLessThan(16 * pixels);
        assertThat(one.rgb()).isNotEqualTo(render(s, opts(96, 64, 1, 1)).rgb());
    }

    @Test
    void nestedSamplesFillEveryCellOnceAtEveryLevel() {
        double[] pos = new double[2];
        for (int l = 0; l <= 3; l++) {
            int side = 1 << l, inherited = 0;
            for (int j = 0; j < side; j++) {
                for (int i = 0; i < side; i++) {
                    if (AdaptiveSampler.samplePosition(17, 5, l, i, j, pos)) inherited++;
                    assertThat((int) (pos[0] * side)).isEqualTo(i);
                    assertThat((int) (pos[1] * side)).isEqualTo(j);
                }
            }
            // each cell of level l − 1 passes its sample to exactly one of its four sub-cells
            assertThat(inherited).isEqualTo(l == 0 ? 0 : side * side / 4);
        }
    }
}
