package rt.cli;

import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.util.List;
import rt.parse.ReadResult;
import rt.parse.SceneReader;
import rt.render.RenderOptions;
import rt.render.Renderer;

/**
 * A batch's first step: the bundled scenes {@code warm-up.rts} (spheres plain, mirrored and
 * stretched, a plane, curved triangles at the top level and in two instances of a model
 * under a BVH, a point and a directional light, shadows, two mirror bounces) and
 * {@code warm-up-flat.rts} (every term off, no mirror, no plane) rendered at 64 × 64 with the
 * batch's mode and sampling, and thrown away.
 *
 * <p>Why: the JIT compiles the hot loops for what it has seen. A batch whose first scenes
 * have only spheres gets loops compiled without the triangle and mesh paths; the first scene
 * with triangles then deoptimises them back to the interpreter, and they are profiled and
 * compiled again, once per new kind of work (over the course suite: 15 C2 uncommon traps
 * without the warm-up, 8 with it, in {@code nearest*}, {@code shade}, {@code trace}, …).
 * Having seen every kind, small, first, they are compiled for all of them at once. No image
 * changes: Java's floating point is the same however the code is compiled.
 */
final class WarmUp {
    static final List<String> SCENES = List.of("warm-up.rts", "warm-up-flat.rts");
    static final int SIZE = 64;

    private WarmUp() {}

    static void run(RenderOptions options) {
        for (String scene : SCENES) {
            ReadResult read = read(scene);
            Renderer renderer = new Renderer(read.scene(), options.withSize(SIZE, SIZE));
            renderer.prepare();
            renderer.render(read.scene().camera());
        }
    }

    static ReadResult read(String resource) {
        try (InputStream in = WarmUp.class.getResourceAsStream(resource)) {
            return SceneReader.read(in);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }
}
