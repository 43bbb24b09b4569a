package rt.render;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;
import rt.parse.SceneReader;
import rt.scene.Scene;

/**
 * Every work-skipping rule casts fewer rays and changes no byte: each scene is rendered
 * with the skips and by the brute-force path that casts every ray and ignores what the
 * skips would have ignored.
 */
class WorkSkippingTest {
    static final String SPHERE_OVER_PLANE = """
            vv 0 1 6 0 -0.2 -1
            cc 0
            vv -3 5 4 0 0 0
            pl 1 0.8
            am 0.2 0.1 0.1
            dm 0.7 0.2 0.2
            sm 0.5 0.5 0.5 32
            vv 0 1 0 1 0 0
            ss 2
            dm 0.6 0.6 0.6
            sm %s 16
            vv 0 0 0 0 1 0
            ps 3
            """;

    static Scene scene(String settings, String planeSpecular, String extra) {
        var read = SceneReader.read(settings + "\n" + SPHERE_OVER_PLANE.formatted(planeSpecular) + extra);
        assertThat(read.diagnostics()).isEmpty();
        return read.scene();
    }

    record Run(Image image, RayStats stats) {}

    static Run render(Scene s, boolean skip) {
        Renderer r = new Renderer(s, RenderOptions.defaults().withSize(64, 48).withThreads(2), skip);
        Image image = r.render(s.camera());
        return new Run(image, r.lastStats());
    }

    /** Renders both ways; asserts identical bytes and returns (skipping, brute force). */
    static Run[] both(Scene s) {
        Run skip = render(s, true), brute = render(s, false);
        assertThat(skip.image().rgb()).isEqualTo(brute.image().rgb());
        assertThat(skip.stats().primary()).isEqualTo(brute.stats().primary());
        return new Run[] {skip, brute};
    }

    @Test
    void shadowsOffCastsNoShadowRays() {
        Run[] r = both(scene("se d s x 1 0.5", "0.3 0.3 0.3", ""));
        assertThat(r[0].stats().shadow()).isZero();
        assertThat(r[1].stats().shadow()).isPositive();
    }

    @Test
    void aLightBehindEverySurfaceCastsNoShadowRays() {
        // a directional light shining up from below: n·l ≤ 0 on the plane's top and the sphere's visible side
        Run[] r = both(scene("se d s a 0 0.5", "0.3 0.3 0.3", "vv 0 0 0 0 1 0\ndl 4 0.9\n"));
        Run skip = r[0], brute = r[1];
        assertThat(brute.stats().shadow()).isGreaterThan(skip.stats().shadow());
        // only the point light's rays remain: at most one per hit
        assertThat(skip.stats().shadow()).isLessThanOrEqualTo(skip.stats().primary());
    }

    @Test
    void aLightOfIntensityZeroCastsNothing() {
        Run[] r = both(scene("se d s a 0 0.5", "0.3 0.3 0.3", "vv 5 5 5 0 0 0\npl 4 0\n"));
        Run without = render(scene("se d s a 0 0.5", "0.3 0.3 0.3", "vv 5 5 5 0 0 0\n"), true);
        assertThat(r[0].stats().shadow()).isEqualTo(without.stats().shadow());
        assertThat(r[1].stats().shadow()).isGreaterThan(without.stats().shadow());
        assertThat(r[0].image().rgb()).isEqualTo(without.image().rgb());
    }

    @Test
    void noMirrorRaysOffASurfaceWithoutSpecularColour() {
        // the sphere keeps k_s = 0.5, the plane has k_s = 0: only sphere hits reflect
        Run[] r = both(scene("se d s a 1 0.5", "0 0 0", ""));
        assertThat(r[0].stats().reflection()).isLessThan(r[1].stats().reflection());
        assertThat(r[0].stats().reflection()).isPositive();
    }

    @Test
    void mirrorDepthZeroCastsNoMirrorRays() {
        Run[] r = both(scene("se d s a 0 0.5", "0.3 0.3 0.3", ""));
        assertThat(r[0].stats().reflection()).isZero();
        assertThat(r[1].stats().reflection()).isZero();
    }

    /** A shiny sphere between two facing mirrors (k_s 0.9, 0.8, 0.7), mirror depth 150: long chains. */
    static final String BETWEEN_MIRRORS = """
            se d s a 150 0.3
            vv 0.3 0.2 1.5 -0.2 -0.1 -1
            cc 0
            vv 0.5 1.5 0.5 0 0 0
            pl 1 0.7
            am 0.05 0.05 0.05
            dm 0.1 0.1 0.1
            sm 0.9 0.8 0.7 32
            vv 0 0 -2 0 0 1
            ps 2
            vv 0 0 2 0 0 -1
            ps 3
            am 0.3 0.1 0.1
            dm 0.6 0.2 0.2
            sm 0.4 0.4 0.4 16
            vv 0.2 -0.3 -0.5 0.4 0 0
            ss 4
            """;

    @Test
    void mirrorChainsStopWhereTheRestCannotChangeAByte() {
        Scene s = SceneReader.read(BETWEEN_MIRRORS).scene();
        Run[] r = both(s); // brute force: every chain to depth m
        assertThat(r[1].stats().reflection()).isEqualTo(64L * 48 * 150);
        assertThat(r[0].stats().reflection()).isLessThan(r[1].stats().reflection() / 2);
        for (RenderOptions o : new RenderOptions[] {RenderOptions.defaults().withSize(32, 24).withSamples(4),
                RenderOptions.defaults().withSize(32, 24).withSamples(16).withAdaptive(1)}) {
            Renderer skip = new Renderer(s, o, true), brute = new Renderer(s, o, false);
            assertThat(skip.render(s.camera()).rgb()).as("%s", o).isEqualTo(brute.render(s.camera()).rgb());
            assertThat(skip.lastStats().reflection()).isLessThan(brute.lastStats().reflection());
        }
    }

    @Test
    void severalSamplesTraceAgainWhereTheMeanCouldRoundEitherWay() {
        // a first pass to within 0.01 (instead of 1e-6) leaves many means undecided: the second pass must settle them
        Scene s = SceneReader.read(BETWEEN_MIRRORS).scene();
        int w = 24, h = 18, spp = 4;
        Tracer coarse = new Tracer(new SceneData(s, Mode.REFERENCE)), exact = new Tracer(new SceneData(s, Mode.REFERENCE, false));
        Renderer.PixelSampler a = new Renderer.PixelSampler(s.camera(), w, h, spp, coarse, 0.01);
        Renderer.PixelSampler b = new Renderer.PixelSampler(s.camera(), w, h, spp, exact);
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) assertThat(a.pixel(x, y)).as("pixel (%d, %d)", x, y).isEqualTo(b.pixel(x, y));
        }
        long retraced = coarse.primaryRays - (long) w * h * spp;
        assertThat(retraced).as("samples traced again").isGreaterThan(w * h * spp / 20);
    }

    @Test
    void ambientOnlyRunsNoLightingLoop() {
        Run[] r = both(scene("se x x a 0 0.5", "0.3 0.3 0.3", ""));
        assertThat(r[0].stats().shadow()).isZero();
        assertThat(r[1].stats().shadow()).isPositive();
    }

    /**
     * Scenes with nothing a ray can hit — lights and a camera only, and a hidden model that is
     * never placed — render without a ray (Renderer#nothingToHit): the same bytes and the same
     * ray counts as the brute-force path that casts them all, in every sampling mode.
     */
    @Test
    void aSceneWithNothingToHitIsRenderedWithoutRays() {
        String[] scenes = {
            "vv 0 0 4 0 0 -1\ncc 0\n",
            "se d s a 3 0.8\nvv 0 0 4 0 0 -1\ncc 0\nvv 1 1 1 0 0 0\npl 1 0.9\nvv 0 0 0 0 1 0\ndl 2 0.5\n",
            "vv 0 0 4 0 0 -1\ncc 0\nso hidden\nvv 0 0 0 1 0 0\nss 1\nvv 0 -1 0 0 1 0\nps 2\neo h\n"};
        RenderOptions base = RenderOptions.defaults().withSize(37, 23).withThreads(2);
        RenderOptions[] modes = {base, base.withSamples(4), base.withSamples(5).withMode(Mode.PRECISE),
            base.withSamples(16).withAdaptive(0), base.withSamples(64).withAdaptive(2)};
        for (String text : scenes) {
            Scene s = SceneReader.read(text).scene();
            for (RenderOptions o : modes) {
                Renderer skip = new Renderer(s, o, true), brute = new Renderer(s, o, false);
                assertThat(skip.nothingToHit()).isTrue();
                assertThat(brute.nothingToHit()).as("the brute-force path casts its rays").isFalse();
                Image a = skip.render(s.camera()), b = brute.render(s.camera());
                assertThat(a.rgb()).as("%s %s", text, o).isEqualTo(b.rgb()).containsOnly(0);
                assertThat(skip.lastStats()).as("%s %s", text, o).isEqualTo(brute.lastStats());
                assertThat(brute.lastStats().primary()).isPositive();
            }
        }
        Scene one = scene("se d s a 1 0.5", "0.3 0.3 0.3", "");
        assertThat(new Renderer(one, base).nothingToHit()).as("a sphere and a plane").isFalse();
    }
}
