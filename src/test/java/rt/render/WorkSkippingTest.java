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

    @Test
    void ambientOnlyRunsNoLightingLoop() {
        Run[] r = both(scene("se x x a 0 0.5", "0.3 0.3 0.3", ""));
        assertThat(r[0].stats().shadow()).isZero();
        assertThat(r[1].stats().shadow()).isPositive();
    }
}
