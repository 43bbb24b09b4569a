package rt.render;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;
import rt.parse.SceneReader;
import rt.scene.Scene;

/**
 * Each shading term against values worked out by hand. The default camera looks down −z and
 * the centre pixel (W/2, H/2) of an even-sized image maps to the ray straight ahead.
 */
class ShadingTest {
    /** A plane z = −2 facing the camera; a point light at (0, 2, 0); the centre pixel hits (0, 0, −2). */
    static final String PLANE = """
            am 0.1 0.2 0.3
            dm 0.5 0.5 0.5
            sm 0.25 0.25 0.25 2
            vv 0 0 -2 0 0 1
            ps 0
            vv 0 2 0 0 0 0
            pl 1 0.8
            """;
    // l = (0, 2, 2)/√8, n = v = (0, 0, 1): n·l = 1/√2; h = normalize(l + v): n·h = cos 22.5°
    static final double NL = 1 / Math.sqrt(2), NH = Math.cos(Math.PI / 8);

    static int centre(String scene) {
        return centre(scene, Mode.REFERENCE);
    }

    static int centre(String scene, Mode mode) {
        Scene s = SceneReader.read(scene).scene();
        Image img = new Renderer(s, new RenderOptions(8, 8, 1, mode, 1)).render(s.camera());
        return img.get(4, 4);
    }

    static int grey(double r, double g, double b) {
        return (level(r) << 16) | (level(g) << 8) | level(b);
    }

    static int level(double c) {
        return (int) Math.floor(255 * Math.min(1, Math.max(0, c)) + 0.5);
    }

    @Test
    void ambientOnly() {
        assertThat(centre("se x x x 0 0.5\n" + PLANE)).isEqualTo(grey(0.05, 0.1, 0.15));
    }

    @Test
    void lambertTerm() {
        double d = 0.5 * 0.8 * NL;
        assertThat(centre("se d x x 0 1\n" + PLANE)).isEqualTo(grey(0.1 + d, 0.2 + d, 0.3 + d));
    }

    @Test
    void blinnPhongTerm() {
        double s = 0.25 * 0.8 * Math.pow(NH, 2);
        assertThat(centre("se x s x 0 1\n" + PLANE)).isEqualTo(grey(0.1 + s, 0.2 + s, 0.3 + s));
    }

    @Test
    void allTermsTogetherAndTheSumIsClamped() {
        double d = 0.5 * 0.8 * NL, s = 0.25 * 0.8 * Math.pow(NH, 2);
        assertThat(centre("se d s a 0 1\n" + PLANE)).isEqualTo(grey(0.1 + d + s, 0.2 + d + s, 0.3 + d + s));
        assertThat(centre("se d s a 0 1\n" + PLANE + "vv 0 2 0 0 0 0\npl 2 1\npl 2 1\n")).isEqualTo(grey(1, 1, 1));
    }

    @Test
    void aLightBehindTheSurfaceContributesNothing() {
        assertThat(centre("se d s a 0 1\n" + PLANE.replace("vv 0 2 0", "vv 0 2 -5"))).isEqualTo(grey(0.1, 0.2, 0.3));
    }

    @Test
    void directionalLight() {
        // light travelling along (0, −1, −1): towards it l = (0, 1, 1)/√2, the same as the point light
        String scene = "se d x x 0 1\n" + PLANE.replace("vv 0 2 0 0 0 0\npl 1 0.8", "vv 5 5 5 0 -3 -3\ndl 1 0.8");
        double d = 0.5 * 0.8 * NL;
        assertThat(centre(scene)).isEqualTo(grey(0.1 + d, 0.2 + d, 0.3 + d));
    }

    @Test
    void aSphereBetweenPointAndLightCastsAShadow() {
        String blocker = "vv 0 1 -1 0.3 0 0\nss 2\n";
        assertThat(centre("se d s a 0 1\n" + PLANE + blocker)).isEqualTo(grey(0.1, 0.2, 0.3));
        double d = 0.5 * 0.8 * NL, s = 0.25 * 0.8 * Math.pow(NH, 2);
        assertThat(centre("se d s x 0 1\n" + PLANE + blocker)).isEqualTo(grey(0.1 + d + s, 0.2 + d + s, 0.3 + d + s));
    }

    @Test
    void mirrorAddsSpecularColourTimesTheReflectedRay() {
        // a mirror plane z = −2 facing us, reflecting a red ambient-only plane behind the camera at z = 5
        String scene = """
                se x x x 1 1
                am 0.1 0.1 0.1
                sm 0.5 0.25 0 1
                vv 0 0 -2 0 0 1
                ps 0
                am 0.8 0 0
                vv 0 0 5 0 0 -1
                ps 1
                """;
        assertThat(centre(scene)).isEqualTo(grey(0.1 + 0.5 * 0.8, 0.1, 0.1));
        assertThat(centre(scene.replace("se x x x 1 1", "se x x x 0 1"))).isEqualTo(grey(0.1, 0.1, 0.1));
    }

    @Test
    void everyRayIsClampedBeforeTheMirrorUsesIt() {
        // the reflected plane is over-bright (ambient 1 + diffuse 1): clamped to 1 before k_s = 0.5 scales it
        String scene = """
                se d x x 1 1
                am 0 0 0
                dm 0 0 0
                sm 0.5 0.5 0.5 1
                vv 0 0 -2 0 0 1
                ps 0
                am 1 1 1
                dm 1 1 1
                vv 0 0 5 0 0 -1
                ps 1
                vv 0 0 0 0 0 0
                pl 2 1
                """;
        assertThat(centre(scene)).isEqualTo(grey(0.5, 0.5, 0.5));
    }

    @Test
    void curvedTriangleUsesTheUnnormalisedBlendInReferenceAndTheUnitOneInPreciseMode() {
        // corner normals tilted ±45° in x: at the centre the blend is (0, 0, 1/√2)·… of length < 1
        String scene = """
                se d x x 0 0
                dm 1 1 1
                vv -1 -1 -2 -1 0 1
                vv 1 -1 -2 1 0 1
                vv 0 1 -2 0 0 1
                ts 0 1 2
                vv 0 0 10 0 0 0
                pl 3 1
                """;
        // hit (0, 0, −2): barycentrics (0.25, 0.25, 0.5); blend = 0.25(−1,0,1)/√2 + 0.25(1,0,1)/√2 + 0.5(0,0,1)
        double nz = 0.5 / Math.sqrt(2) + 0.5;
        assertThat(centre(scene)).isEqualTo(grey(nz, nz, nz));
        assertThat(centre(scene, Mode.PRECISE)).isEqualTo(grey(1, 1, 1));
    }

    @Test
    void twoSidedSurfacesAreLitFromBehind() {
        // the plane's normal points away from the camera, the light is on the camera's side
        double d = 0.5 * 0.8 * NL;
        assertThat(centre("se d x x 0 1\n" + PLANE.replace("vv 0 0 -2 0 0 1", "vv 0 0 -2 0 0 -1")))
                .isEqualTo(grey(0.1 + d, 0.2 + d, 0.3 + d));
    }

    @Test
    void nothingHitIsBlack() {
        assertThat(centre("vv 0 0 5 1 0 0\nss 0\n")).isZero();
    }
}
