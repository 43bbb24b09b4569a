package rt.window;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.util.Optional;
import org.junit.jupiter.api.Test;
import rt.math.Vec3;
import rt.parse.SceneReader;
import rt.scene.Camera;
import rt.scene.Scene;

class SceneExtentTest {
    static Scene scene(String text) throws IOException {
        return SceneReader.read(new ByteArrayInputStream(text.getBytes(StandardCharsets.US_ASCII))).scene();
    }

    @Test
    void boundsSpheresAndTransformedTrianglesButNotPlanes() throws IOException {
        SceneExtent e = SceneExtent.of(scene("""
                vv 0 10 0 10 0 0
                ss 0
                vv 0 0 0 0 1 0
                ps 1
                tx 100 0 0
                vv 0 0 0 0 0 0
                vv 1 0 0 0 0 0
                vv 0 1 -5 0 0 0
                ts 2 3 4
                """)).orElseThrow();
        assertClose(e.min(), new Vec3(-10, 0, -10));
        assertClose(e.max(), new Vec3(101, 20, 10));
    }

    @Test
    void aScaledSphereInAModelInstanceIsItsEllipsoid() throws IOException {
        SceneExtent e = SceneExtent.of(scene("""
                so ball
                vv 0 0 0 1 0 0
                ss 0
                eo h
                tx 5 0 0
                hx 3 0 0 0  0 1 0 0  0 0 2 0
                io ball
                """)).orElseThrow();
        assertClose(e.min(), new Vec3(2, -1, -2));
        assertClose(e.max(), new Vec3(8, 1, 2));
    }

    @Test
    void aSceneOfPlanesOnlyHasNoExtentAndAUnitStep() throws IOException {
        Scene s = scene("vv 0 0 0 0 1 0\nps 0\n");
        assertThat(SceneExtent.of(s)).isEmpty();
        assertThat(SceneExtent.defaultStep(s.camera(), Optional.empty())).isEqualTo(1);
    }

    @Test
    void defaultStepIsATwentiethOfTheViewingDistance() {
        Optional<SceneExtent> box = Optional.of(new SceneExtent(new Vec3(-1, -1, -1), new Vec3(1, 1, 1)));
        Camera far = Camera.looking(new Vec3(0, 0, 40), new Vec3(0, 0, -1)).orElseThrow();
        assertThat(SceneExtent.defaultStep(far, box)).isCloseTo(2, within(1e-12));
        // inside the box: the half-diagonal √3 sets the scale
        assertThat(SceneExtent.defaultStep(Camera.DEFAULT, box)).isCloseTo(Math.sqrt(3) / 20, within(1e-12));
    }

    private static void assertClose(Vec3 actual, Vec3 expected) {
        assertThat(actual.minus(expected).maxAbs()).as("%s vs %s", actual, expected).isLessThan(1e-9);
    }
}
