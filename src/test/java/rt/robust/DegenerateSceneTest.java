package rt.robust;

import static org.assertj.core.api.Assertions.assertThat;
import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;

import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import rt.parse.ReadResult;
import rt.parse.SceneReader;
import rt.render.ColourProbe;
import rt.render.Image;
import rt.render.Mode;
import rt.render.RenderOptions;
import rt.render.Renderer;
import rt.scene.Scene;

/**
 * RTS-SPEC §5, "no NaN or infinity ever reaches a pixel, whatever the input": degenerate
 * and extreme scenes are read, every colour the tracer computes is checked to be finite
 * before it is clamped (via {@link ColourProbe}), in both modes, and the scene renders
 * through the real {@link Renderer} without hanging (the time limit is a hang guard, far
 * above the expected time, not a benchmark).
 */
class DegenerateSceneTest {
    static final String LIT = "vv 0 0 10 0 0 0\npl 0 0.8\nvv 0 0 0 1 -1 -1\ndl 1 0.5\n"; // vertices 0, 1

    static Stream<Arguments> scenes() {
        List<Arguments> a = new ArrayList<>();
        a.add(Arguments.of("empty input", ""));
        a.add(Arguments.of("only comments and blank lines", "## nothing\n\n   \n\t\n## more\n"));
        a.add(Arguments.of("lights but no surfaces", LIT));
        a.add(Arguments.of("zero-area and repeated-vertex triangles", LIT
                + "vv -1 0 -5 0 0 0\nvv 0 0 -5 0 0 0\nvv 1 0 -5 0 0 0\nts 2 3 4\nts 2 2 3\nts 3 3 3\nts 2 4 2\n"));
        a.add(Arguments.of("slivers: 1e4 long, 1e-9 wide; and tiny triangles", LIT
                + "vv -5000 0 -20 0 0 0\nvv 5000 0 -20 0 0 0\nvv 0 1e-9 -20 0 0 0\nts 2 3 4\n"
                + "vv 0 0 -3 0 0 0\nvv 1e-160 0 -3 0 0 0\nvv 0 1e-160 -3 0 0 0\nts 5 6 7\n"
                + "vv 0.5 0 -3 0 0 1\nvv 0.5000001 0 -3 0 0 1\nvv 0.5 0.0000001 -3 0 0 1\nts 8 9 10\n"));
        a.add(Arguments.of("zero and extreme radii", LIT
                + "vv 0 0 -5 0 0 0\nss 2\nvv 0 0 -5 1e-300 0 0\nss 3\nvv 0 0 -5 1e300 0 0\nss 4\nvv 1 0 -5 1e-160 0 0\nss 5\n"));
        a.add(Arguments.of("zero normals: plane, flat and curved triangles, opposed corner normals", LIT
                + "vv 0 -1 0 0 0 0\nps 2\n"
                + "vv -1 -1 -4 0 0 1\nvv 1 -1 -4 0 0 0\nvv 0 1 -4 0 0 1\nts 3 4 5\n"
                + "vv -1 -1 -3 1 0 0\nvv 1 -1 -3 -1 0 0\nvv 0 1 -3 0 0 1\nts 6 7 8\n"
                + "vv -1 -1 -2 0 0 1\nvv 1 -1 -2 0 0 -1\nvv 0 1 -2 0 0 1\nts 9 10 11\n"
                + "vv 0 -2 0 1e-200 1e-200 0\nps 12\n"));
        a.add(Arguments.of("singular CMTs: zero row, zero matrix, near-singular, undone", LIT
                + "vv 0 0 -5 1 0 0\n"
                + "hx 1 0 0 0 0 0 0 0 0 0 1 0\nss 2\nts 2 2 2\nps 2\nux\n"
                + "hx 0 0 0 0 0 0 0 0 0 0 0 0\nss 2\nux\n"
                + "hx 1 0 0 0 0 1 0 0 0 0 1e-13 0\nss 2\nix\n"
                + "hx 1 0 0 0 0 1 0 0 0 0 1e-11 0\nss 2\nix\n"
                + "so m\nss 2\neo h\nhx 1 0 0 0 0 0 0 0 0 0 1 0\nio m\nix\nss 2\n"));
        a.add(Arguments.of("overflowing transforms", LIT
                + "vv 0 0 -5 1 0 0\nvv -1 -1 -6 0 0 1\nvv 1 -1 -6 0 0 1\nvv 0 1 -6 0 0 1\n"
                + "tx 1e308 0 0\ntx 1e308 0 0\nss 2\nts 3 4 5\nps 2\nix\n"
                + "hx 1e300 0 0 0 0 1e300 0 0 0 0 1e300 0\nss 2\nts 3 4 5\nix\n"
                + "hx 1e-300 0 0 0 0 1e-300 0 0 0 0 1e-300 0\nss 2\nts 3 4 5\nps 2\nix\n"
                + "hx 1e200 0 0 0 0 1e-200 0 0 0 0 1 0\nss 2\nps 2\nix\nrx 1e300 -1e300 3e299\nss 2\nts 3 4 5\nps 2\n"));
        a.add(Arguments.of("huge and tiny coordinates", LIT
                + "vv 1e300 1e300 -1e300 1 0 0\nss 2\nvv 1e-300 0 -1 1e-300 0 0\nss 3\nvv 0 -1e300 0 0 1 0\nps 4\n"
                + "vv 1e200 0 -1e200 0 0 0\nvv -1e200 0 -1e200 0 0 0\nvv 0 1e200 -1e200 0 0 0\nts 5 6 7\n"
                + "vv 1e-300 1e-300 1e-300 0 0 0\npl 8 1\nvv 1e300 1e300 1e300 1 1 1\npl 9 1\ndl 9 1\n"));
        a.add(Arguments.of("camera inside a sphere, lights outside", LIT + "vv 0 0 0 5 0 0\nss 2\nvv 0 -2 0 0 1 0\nps 3\n"));
        a.add(Arguments.of("light inside a sphere, camera outside", "vv 0 0 -10 0 0 0\npl 0 1\nvv 0 0 -10 2 0 0\nss 1\n"
                + "vv 0 0 -10 3 0 0\nss 2\nvv 0 -2 0 0 1 0\nps 3\n"));
        a.add(Arguments.of("lights exactly on surfaces", "vv 0 -1 0 0 1 0\nps 0\npl 0 1\nvv 0 0 -6 1 0 0\nss 1\n"
                + "vv 1 0 -6 0 0 0\npl 2 1\nvv -1 -1 -4 0 0 0\nvv 1 -1 -4 0 0 0\nvv 0 1 -4 0 0 0\nts 3 4 5\npl 3 1\npl 4 1\n"
                + "vv 0 0 0 0 0 0\npl 6 1\n"));
        a.add(Arguments.of("camera exactly on a surface and at a light", "vv 0 0 0 0 0 -1\ncc 0\npl 0 1\nvv 0 0 -1 1 0 0\nss 1\n"
                + "vv 0 0 0 0 0 1\nps 2\n"));
        a.add(Arguments.of("facing perfect mirrors with depth 1e9", "se d s a 1000000000 1\nsm 1 1 1 128\nam 0.1 0.1 0.1\n"
                + "vv 0 0 -1 0 0 1\nps 0\nvv 0 0 1 0 0 -1\nps 1\nvv 0 -1 0 0 1 0\nps 2\nvv 0 1 0 0 -1 0\nps 3\n"
                + "vv -1 0 0 1 0 0\nps 4\nvv 1 0 0 -1 0 0\nps 5\nvv 0 0 0 0 0 0\npl 6 1\n"));
        a.add(Arguments.of("mirror spheres, depth 1e9", "se d s a 1000000000 1\nsm 1 1 1 1\n" + LIT
                + "vv -1 0 -4 1 0 0\nss 2\nvv 1 0 -4 1 0 0\nss 3\nvv 0 1.8 -4 1 0 0\nss 4\nvv 0 0 0 100 0 0\nss 5\n"));
        a.add(Arguments.of("depth overflowing a long", "se d s a 99999999999999999999999 1\nsm 1 1 1 1\n" + LIT
                + "vv 0 0 -4 1 0 0\nss 2\nvv 0 0 0 100 0 0\nss 3\n"));
        StringBuilder many = new StringBuilder("se d s a 2 0.1\nvv 0 -1 0 0 1 0\nps 0\nvv 0 0 -5 1 0 0\nss 1\nsm 0.5 0.5 0.5 32\n");
        SplittableRandom rnd = new SplittableRandom(3);
        for (int i = 0; i < 3000; i++) {
            many.append("vv ").append(rnd.nextDouble(-20, 20)).append(' ').append(rnd.nextDouble(-0.5, 20)).append(' ')
                    .append(rnd.nextDouble(-30, 10)).append(" 0 0 0\npl ").append(i + 2).append(" 0.0003\n");
        }
        a.add(Arguments.of("3000 point lights", many.toString()));
        StringBuilder deep = new StringBuilder(LIT + "vv 0 0 -5 0.5 0 0\nso m0\nss 2\neo h\n");
        for (int i = 1; i <= 40; i++) deep.append("so m").append(i).append("\ntx 0.01 0 0\nio m").append(i - 1).append("\nix\neo h\n");
        deep.append("io m40\nio m40\n");
        a.add(Arguments.of("deep model nesting", deep.toString()));
        a.add(Arguments.of("cycles and self-instances", LIT + "vv 0 0 -5 1 0 0\nso a\nss 2\nio b\neo x\nso b\nio a\nio b\neo x\nio a\nio c\n"));
        return a.stream();
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("scenes")
    void rendersWithFiniteColoursAndWithoutHanging(String name, String text) {
        assertTimeoutPreemptively(Duration.ofSeconds(30), () -> {
            ReadResult read = SceneReader.read(text);
            for (Mode mode : Mode.values()) {
                ColourProbe.Result r = ColourProbe.probe(read.scene(), mode, 48, 48);
                assertThat(r.nonFiniteColours()).as("%s: NaN/inf colours in %s mode", name, mode).isZero();
                assertThat(r.outOfRangePixels()).as("%s: pixels outside [0,1] in %s mode", name, mode).isZero();
                Image img = new Renderer(read.scene(), new RenderOptions(48, 48, 2, mode, 2)).render(read.scene().camera());
                assertThat(img.rgb()).hasSize(48 * 48);
            }
        });
    }

    @Test
    void blackFacingPerfectMirrorsStopAtTheHardBound() {
        // nothing along the chains is lit (k_a = k_d = 0, specular off): the colour with the rest black
        // stays 0 and with the rest white 1, for ever, so every chain goes to the hard bound, no further
        String text = "se d x a 1000000000 1\nam 0 0 0\ndm 0 0 0\nsm 1 1 1 1\n"
                + "vv 0 0 -1 0 0 1\nps 0\nvv 0 0 1 0 0 -1\nps 1\nvv 0.3 0.2 0 0 0 0\npl 2 1\n";
        Scene scene = SceneReader.read(text).scene();
        assertTimeoutPreemptively(Duration.ofSeconds(60), () -> {
            for (Mode mode : Mode.values()) {
                long start = System.nanoTime();
                Renderer r = new Renderer(scene, new RenderOptions(16, 16, 1, mode, 2));
                Image img = r.render(scene.camera());
                System.out.printf("black facing mirrors, depth 1e9, 16x16, %s: %d mirror rays in %.2f s%n", mode,
                        r.lastStats().reflection(), (System.nanoTime() - start) / 1e9);
                assertThat(r.lastStats().reflection()).isEqualTo(16L * 16 * Renderer.MAX_MIRROR_DEPTH);
                assertThat(img.rgb()).containsOnly(0);
                assertThat(ColourProbe.probe(scene, mode, 4, 4).clean()).isTrue();
            }
        });
    }
}
