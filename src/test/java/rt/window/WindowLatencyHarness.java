package rt.window;

import java.awt.event.KeyEvent;
import java.io.FileInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.ArrayBlockingQueue;
import java.util.concurrent.BlockingQueue;
import java.util.concurrent.TimeUnit;
import rt.parse.SceneReader;
import rt.render.RenderOptions;
import rt.scene.Scene;

/**
 * Prints key-to-screen latencies of the window (a harness, not a test): for each scene, opens
 * the window at 512×512, presses Right/Left alternately, and times from just before the key
 * event is dispatched to the end of the paint that shows the first (coarse) and the first
 * full-resolution frame of the new view. The next key comes as soon as the full frame is
 * shown, so each press also abandons the 4 spp pass in progress; with
 * {@code -Drt.harness.settle=true} it comes only once the last stage is done (an idle window).
 *
 * Also printed: the median time the full stage itself took to render, and the same frame
 * rendered alone (no window) at the end, both to tell the window's own overhead from the
 * renderer's speed on a busy machine.
 *
 * <pre>DISPLAY=:99 java -cp target/classes:target/test-classes rt.window.WindowLatencyHarness ../shared/reference/*.rts</pre>
 */
public final class WindowLatencyHarness {
    private static final int WARM_UP = 8, PRESSES = 20;
    private static final boolean SETTLE = Boolean.getBoolean("rt.harness.settle");

    public static void main(String[] args) throws Exception {
        System.out.printf("keys pressed %s; %d cores%n", SETTLE ? "when the window is idle" : "while the 4 spp stage renders",
                Runtime.getRuntime().availableProcessors());
        System.out.printf("%-26s %28s %28s %16s %12s%n", "scene (512x512)", "coarse ms: min/median/max", "full ms: min/median/max", "of it rendering", "render alone");
        int status = 1;
        try {
            for (String a : args) measure(Path.of(a));
            status = 0;
        } finally {
            System.exit(status); // the AWT threads would keep the JVM alive
        }
    }

    private static void measure(Path file) throws IOException, InterruptedException {
        Scene scene;
        try (InputStream in = new FileInputStream(file.toFile())) {
            scene = SceneReader.read(in).scene();
        }
        PrintStream quiet = new PrintStream(java.io.OutputStream.nullOutputStream());
        ViewWindow w = ViewWindow.open(scene, RenderOptions.defaults(), Files.createTempDirectory("rt-latency"), quiet, quiet);
        BlockingQueue<long[]> shown = new ArrayBlockingQueue<>(64); // generation, full?, nanos, last?, render nanos
        ViewWindow.onEventThread(() -> w.panel().addShownListener(
                (f, t) -> shown.offer(new long[] {f.generation(), f.stage().fullSize() && f.stage().samples() == 1 ? 1 : 0, t,
                        f.last() ? 1 : 0, f.renderNanos()})));
        while (!fullShown(w)) Thread.sleep(10); // the listener may come after the first frames
        List<Double> coarse = new ArrayList<>(), full = new ArrayList<>(), fullRender = new ArrayList<>();
        for (int i = 0; i < WARM_UP + PRESSES; i++) {
            int key = i % 2 == 0 ? KeyEvent.VK_RIGHT : KeyEvent.VK_LEFT;
            long[] sent = new long[2];
            shown.clear();
            ViewWindow.onEventThread(() -> {
                sent[0] = System.nanoTime();
                var p = w.panel();
                p.dispatchEvent(new KeyEvent(p, KeyEvent.KEY_PRESSED, System.currentTimeMillis(), 0, key, KeyEvent.CHAR_UNDEFINED));
                sent[1] = p.frame().generation() + 1;
            });
            long[] first = next(shown, sent[1]);
            long[] f = first[1] == 1 ? first : awaitFull(shown, sent[1]);
            if (SETTLE) while (next(shown, sent[1])[3] == 0) { /* until the last stage is on screen */ }
            if (i >= WARM_UP) {
                coarse.add((first[2] - sent[0]) / 1e6);
                full.add((f[2] - sent[0]) / 1e6);
                fullRender.add(f[4] / 1e6);
            }
        }
        ViewWindow.onEventThread(w::close);
        // the same full frame rendered alone, interleaved in this run: the window's overhead is the difference
        rt.render.Renderer alone = new rt.render.Renderer(scene, RenderOptions.defaults());
        List<Double> direct = new ArrayList<>();
        for (int i = 0; i < 7; i++) {
            long t = System.nanoTime();
            alone.render(scene.camera(), 512, 512, 1, () -> false, n -> {});
            direct.add((System.nanoTime() - t) / 1e6);
        }
        System.out.printf(Locale.ROOT, "%-26s %12s %28s %14.1f %12.1f%n", file.getFileName(), summary(coarse), summary(full),
                median(fullRender), median(direct));
    }

    private static boolean fullShown(ViewWindow w) {
        boolean[] r = new boolean[1];
        ViewWindow.onEventThread(() -> {
            var f = w.panel().frame();
            r[0] = f != null && f.stage().fullSize();
        });
        return r[0];
    }

    /** The next shown frame of view {@code generation}. */
    private static long[] next(BlockingQueue<long[]> q, long generation) throws InterruptedException {
        while (true) {
            long[] s = q.poll(120, TimeUnit.SECONDS);
            if (s == null) throw new IllegalStateException("no frame shown");
            if (s[0] == generation) return s;
        }
    }

    private static long[] awaitFull(BlockingQueue<long[]> q, long generation) throws InterruptedException {
        while (true) {
            long[] s = next(q, generation);
            if (s[1] == 1) return s;
        }
    }

    /** min / median / max, ms. */
    static String summary(List<Double> v) {
        double min = v.stream().mapToDouble(Double::doubleValue).min().orElse(0);
        return String.format(Locale.ROOT, "%6.1f / %6.1f / %6.1f", min, median(v), max(v));
    }

    static double median(List<Double> v) {
        double[] a = v.stream().mapToDouble(Double::doubleValue).sorted().toArray();
        return a.length % 2 == 1 ? a[a.length / 2] : (a[a.length / 2 - 1] + a[a.length / 2]) / 2;
    }

    private static double max(List<Double> v) { return v.stream().mapToDouble(Double::doubleValue).max().orElse(0); }

    private WindowLatencyHarness() {}

}
