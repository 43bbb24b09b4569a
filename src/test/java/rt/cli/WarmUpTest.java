package rt.cli;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;
import rt.parse.ReadResult;
import rt.render.RenderOptions;
import rt.render.Mode;
import rt.render.Renderer;
import rt.scene.Light;
import rt.scene.Settings;

/** The batch's warm-up scenes still read cleanly and still hold every kind of work they are there to show the JIT. */
class WarmUpTest {
    @Test
    void theLitSceneHasEveryKindOfSurfaceLightAndRay() throws java.io.IOException {
        ReadResult read = WarmUp.read("warm-up.rts");
        assertThat(read.diagnostics()).isEmpty();
        Settings s = read.scene().settings();
        assertThat(s.diffuse() && s.specular() && s.shadows()).isTrue();
        assertThat(s.mirrorDepth()).isGreaterThanOrEqualTo(2);
        assertThat(read.scene().lights()).hasAtLeastOneElementOfType(Light.Point.class)
                .hasAtLeastOneElementOfType(Light.Directional.class);
        Renderer r = new Renderer(read.scene(), new RenderOptions(8, 8, 1, Mode.REFERENCE, 1));
        r.prepare();
        assertThat(r.meshInstanceCount()).as("top-level triangles and two model instances").isGreaterThanOrEqualTo(3);
        assertThat(r.bvhNodeCount()).as("a mesh big enough for a BVH").isPositive();
        assertThat(new String(WarmUp.class.getResourceAsStream("warm-up.rts").readAllBytes(), java.nio.charset.StandardCharsets.US_ASCII))
                .as("spheres (one under a non-uniform hx), a plane, curved triangles, a model, rebased indices")
                .contains("\nss ", "\nps ", "\nts ", "\nhx ", "\nso ", "\nio ", "\nrv ");
    }

    @Test
    void theFlatSceneTurnsEveryTermOff() {
        ReadResult read = WarmUp.read("warm-up-flat.rts");
        assertThat(read.diagnostics()).isEmpty();
        assertThat(read.scene().settings()).isEqualTo(new Settings(false, false, false, 0, 1));
        assertThat(read.scene().lights()).isEmpty();
    }
}
