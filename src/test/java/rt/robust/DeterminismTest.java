package rt.robust;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import rt.output.PngWriter;
import rt.parse.SceneReader;
import rt.render.Image;
import rt.render.Mode;
import rt.render.RenderOptions;
import rt.render.Renderer;
import rt.scene.Scene;

/**
 * RTS-SPEC §5: the same input and options give the same bytes, whatever the number of
 * threads. Every scene in scenes/, every reference scene (../shared/reference, when it is
 * there) and the stress scenes of these tests is rendered in both modes, on 1 to 8 threads
 * and twice on one thread, with 1 and 4 samples per pixel (stress scenes: 1); all PNGs must
 * be identical.
 */
class DeterminismTest {
    static final int SIZE = 80; // 3×3 tiles of 32: enough work for eight threads to interleave

    static Stream<Arguments> scenes() throws IOException {
        List<Arguments> out = new ArrayList<>();
        for (Path dir : new Path[] {Path.of("scenes"), Path.of("../shared/reference")}) {
            if (!Files.isDirectory(dir)) continue;
            try (Stream<Path> files = Files.list(dir)) {
                for (Path f : files.filter(p -> p.toString().endsWith(".rts")).sorted().toList()) {
                    out.add(Arguments.of(f.toString(), read(f)));
                }
            }
        }
        // the degenerate scenes, but for the 3000-light one (3000 shadow rays a pixel: slow, and
        // the same code path as any lit scene)
        DegenerateSceneTest.scenes().filter(a -> !((String) a.get()[0]).contains("3000"))
                .forEach(a -> out.add(Arguments.of("stress: " + a.get()[0], SceneReader.read((String) a.get()[1]).scene())));
        out.add(Arguments.of("stress: ellipsoid far out", AcneTest.scene("ellipsoid", 0.01, new double[] {9999.9999, 9999.9999, -9999.9999}, false, true)));
        out.add(Arguments.of("stress: mesh", AcneTest.scene("mesh", 100, new double[] {-9999.9999, 0.0001, 5000}, true, true)));
        out.add(Arguments.of("stress: contact", ContactShadowTest.scene(0.0001, new double[] {9999.9999, -9999.9999, 9999.9999})));
        return out.stream();
    }

    private static Scene read(Path f) {
        try (InputStream in = Files.newInputStream(f)) {
            return SceneReader.read(in).scene();
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("scenes")
    void sameBytesOnAnyNumberOfThreadsAndEveryRun(String name, Scene scene) throws IOException {
        for (Mode mode : Mode.values()) {
            for (int spp : name.startsWith("stress") ? new int[] {1} : new int[] {1, 4}) {
                byte[] first = png(scene, mode, spp, 1);
                assertThat(png(scene, mode, spp, 1)).as("%s %s spp=%d: second run", name, mode, spp).isEqualTo(first);
                for (int threads = 2; threads <= 8; threads++) {
                    assertThat(png(scene, mode, spp, threads)).as("%s %s spp=%d on %d threads", name, mode, spp, threads)
                            .isEqualTo(first);
                }
            }
        }
    }

    private static byte[] png(Scene s, Mode mode, int spp, int threads) throws IOException {
        Image img = new Renderer(s, new RenderOptions(SIZE, SIZE, spp, mode, threads)).render(s.camera());
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        PngWriter.write(img, out);
        return out.toByteArray();
    }
}
