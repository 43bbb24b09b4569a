package rt.cli;

import java.util.Locale;
import rt.parse.ReadResult;
import rt.parse.SceneReader;
import rt.render.RenderOptions;
import rt.render.Renderer;
import rt.scene.Scene;

/**
 * Gets the render path compiled while a big scene is still being read and its BVH built.
 * Those are single-threaded, so on a machine with two or more cores one core would wait;
 * this thread renders a small built-in scene of the same kinds of surface (a curved mesh
 * under a BVH, spheres, a plane, point lights, shadows, one mirror bounce) over and over on
 * it, so that the JIT has profiled and compiled the tracer before the real render starts,
 * instead of compiling it on the render threads' cores while they run it slowly. It stops
 * when the real render begins. It shares nothing with the real render: the image is the same
 * with or without it.
 */
final class WarmUp {
    /** Inputs at least this big (bytes) take long enough to read to be worth it: about 20 ms of reading. */
    static final long MIN_INPUT_BYTES = 1 << 20;

    private volatile boolean stop;
    private final Thread thread;

    private WarmUp(RenderOptions options) {
        thread = new Thread(() -> run(options), "rt-warm-up");
        thread.setDaemon(true);
    }

    /** Starts warming up for renders with {@code options} if the machine has a core to spare, else returns null. */
    static WarmUp startIfUseful(RenderOptions options) {
        if (Runtime.getRuntime().availableProcessors() < 2 || options.threads() < 2) return null;
        WarmUp w = new WarmUp(options);
        w.thread.start();
        return w;
    }

    /** Stops the warm-up (at its next row of pixels); returns at once. */
    void stop() { stop = true; }

    private void run(RenderOptions options) {
        try {
            ReadResult read = SceneReader.read(scene());
            Scene scene = read.scene();
            Renderer r = new Renderer(scene, RenderOptions.defaults().withSize(48, 48).withThreads(1).withMode(options.mode()));
            while (!stop) r.render(scene.camera(), 48, 48, 1, () -> stop, tiles -> {});
        } catch (RuntimeException | Error e) {
            // only ever a lost speed-up: the real render does not depend on this thread
        }
    }

    /** The size of the input about to be read, as far as it is known without reading it (0 for a pipe). */
    static long inputBytes(java.util.List<java.nio.file.Path> files) {
        try {
            if (files.isEmpty()) return System.in.available(); // a redirected file: the bytes left in it
            long n = 0;
            for (java.nio.file.Path f : files) n += java.nio.file.Files.size(f);
            return n;
        } catch (java.io.IOException e) {
            return 0; // the reader will say what is wrong
        }
    }

    /** A bumpy curved grid of 242 triangles between two spheres, on a plane, lit by two point lights. */
    static String scene() {
        StringBuilder s = new StringBuilder("se d s a 1 0.25\n");
        s.append("vv 0 2.2 6 0 -0.35 -1\nvv -4 6 4 0 0 0\nvv 4 5 5 0 0 0\nvv 0 0 0 0 1 0\n");
        s.append("vv -2.1 0.7 0 0.7 0 0\nvv 2.1 0.6 0.5 0.6 0 0\n");
        s.append("cc 0\npl 1 0.75\npl 2 0.3\n");
        s.append("am 0.15 0.15 0.16\ndm 0.55 0.55 0.57\nsm 0.15 0.15 0.15 128\nps 3\n");
        s.append("am 0.3 0.1 0.1\ndm 0.6 0.2 0.2\nsm 0.5 0.5 0.5 32\nss 4\nss 5\n");
        s.append("am 0.82 0.65 0.5\ndm 0.82 0.65 0.5\nsm 0.06 0.06 0.06 32\n");
        int n = 12, base = 6;
        for (int i = 0; i < n; i++) {
            for (int j = 0; j < n; j++) {
                double x = -1.5 + 3.0 * i / (n - 1), z = -1.5 + 3.0 * j / (n - 1);
                double y = 0.9 + 0.35 * Math.sin(2.1 * x) * Math.cos(1.7 * z);
                double gx = 0.35 * 2.1 * Math.cos(2.1 * x) * Math.cos(1.7 * z), gz = -0.35 * 1.7 * Math.sin(2.1 * x) * Math.sin(1.7 * z);
                s.append(String.format(Locale.ROOT, "vv %.4f %.4f %.4f %.4f 1 %.4f%n", x, y, z, -gx, -gz));
            }
        }
        for (int i = 0; i + 1 < n; i++) {
            for (int j = 0; j + 1 < n; j++) {
                int a = base + i * n + j, b = a + 1, c = a + n, d = c + 1;
                s.append("ts ").append(a).append(' ').append(c).append(' ').append(b).append('\n');
                s.append("ts ").append(b).append(' ').append(c).append(' ').append(d).append('\n');
            }
        }
        return s.toString();
    }
}
