package rt.window;

import java.io.IOException;
import java.io.OutputStream;
import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.BlockingQueue;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.concurrent.TimeUnit;
import rt.math.Vec3;
import rt.parse.SceneReader;
import rt.render.RenderOptions;
import rt.scene.Camera;
import rt.scene.Scene;

/**
 * Prints save-to-screen latencies of the window following its file (a harness, not a test):
 * for each scene, copies it to a temporary directory, opens the window on the copy at
 * 512×512 as {@code rt --window FILE} does, and saves the file again and again from outside,
 * timing from just before the write to the end of the paint that shows the new save's first
 * (coarse) frame and its first full-resolution frame. Two kinds of save, 10 timed each after
 * 2 to warm up: the camera line changed (the view turned by ±10°), and a sphere added or taken
 * away with the camera line unchanged (the user's view kept). Then a broken save (a reference
 * to a vertex that does not exist): the time until its message is listed, and whether the
 * picture stayed. Each save comes once the last stage of the previous one is on screen. Last,
 * the median of 5 renders of the full frame alone (no window), to tell the reload's own cost
 * from the renderer's speed on a busy machine.
 *
 * <pre>DISPLAY=:99 java -cp target/classes:target/test-classes rt.window.ReloadLatencyHarness ../shared/reference/*.rts</pre>
 */
public final class ReloadLatencyHarness {
    private static final int WARM_UP = 2, SAVES = 10;

    public static void main(String[] args) throws Exception {
        System.out.printf("save to screen, %d cores; ms min / median / max over %d saves%n", Runtime.getRuntime().availableProcessors(), SAVES);
        System.out.printf("%-26s %26s %26s %26s %26s %12s   %s%n", "scene (512x512)", "camera changed: first", "camera changed: full",
                "view kept: first", "view kept: full", "render alone", "broken save");
        int status = 1;
        try {
            for (String a : args) measure(Path.of(a));
            status = 0;
        } catch (Exception | Error e) {
            e.printStackTrace();
        } finally {
            System.exit(status); // the AWT threads would keep the JVM alive
        }
    }

    private static void measure(Path original) throws Exception {
        String text = Files.readString(original);
        Scene scene = SceneReader.read(text).scene();
        Path dir = Files.createTempDirectory("rt-reload");
        Path file = Files.writeString(dir.resolve(original.getFileName()), text);
        PrintStream quiet = new PrintStream(OutputStream.nullOutputStream());
        ViewWindow w = ViewWindowReloadTest.open(List.of(file), RenderOptions.defaults(), dir, quiet);
        BlockingQueue<long[]> shown = new LinkedBlockingQueue<>(); // scene version, full?, nanos, last?
        ViewWindow.onEventThread(() -> w.panel().addShownListener((f, t) -> shown.offer(new long[] {f.scene(),
            f.stage().fullSize() && f.stage().samples() == 1 ? 1 : 0, t, f.last() ? 1 : 0})));
        awaitLast(w, 1);

        Camera c = scene.camera();
        String[] turned = {text + "\n" + ViewExport.sceneLines(turn(c, 10)), text + "\n" + ViewExport.sceneLines(turn(c, -10))};
        String[] sphere = {text + "\n" + sphereInView(scene), text};
        List<Double> camFirst = new ArrayList<>(), camFull = new ArrayList<>(), keptFirst = new ArrayList<>(), keptFull = new ArrayList<>();
        int unchangedPictures = 0;
        for (int i = 0; i < WARM_UP + SAVES; i++) unchangedPictures += save(w, file, turned[i % 2], shown, i < WARM_UP ? null : camFirst,
                i < WARM_UP ? null : camFull);
        Files.writeString(file, text); // back to the scene's camera
        awaitLast(w, w.sceneVersion().number() + 1);
        for (int i = 0; i < WARM_UP + SAVES; i++) unchangedPictures += save(w, file, sphere[i % 2], shown, i < WARM_UP ? null : keptFirst,
                i < WARM_UP ? null : keptFull);

        // a broken save: the picture stays, the message is listed
        long good = w.sceneVersion().number();
        int[] before = ViewWindowTest.pixels(ViewWindowTest.onEdt(() -> w.panel().snapshot()));
        long t0 = System.nanoTime();
        Files.writeString(file, text + "\nss 99999\n");
        while (!ViewWindowTest.onEdt(() -> w.messages().rowCount() > 0)) Thread.sleep(1);
        double listed = (System.nanoTime() - t0) / 1e6;
        Thread.sleep(500);
        boolean kept = w.sceneVersion().number() == good
                && java.util.Arrays.equals(before, ViewWindowTest.pixels(ViewWindowTest.onEdt(() -> w.panel().snapshot())));
        ViewWindow.onEventThread(w::close);
        // the full frame rendered alone, in this run: what the renderer itself needs of the full-frame time
        rt.render.Renderer alone = new rt.render.Renderer(scene, RenderOptions.defaults());
        List<Double> direct = new ArrayList<>();
        for (int i = 0; i < 5; i++) {
            long t = System.nanoTime();
            alone.render(c, 512, 512, 1, () -> false, n -> {});
            direct.add((System.nanoTime() - t) / 1e6);
        }
        System.out.printf(Locale.ROOT, "%-26s %26s %26s %26s %26s %12.1f   listed in %.0f ms, picture %s%s%n", original.getFileName(),
                WindowLatencyHarness.summary(camFirst), WindowLatencyHarness.summary(camFull),
                WindowLatencyHarness.summary(keptFirst), WindowLatencyHarness.summary(keptFull), WindowLatencyHarness.median(direct), listed,
                kept ? "kept" : "CHANGED", unchangedPictures == 0 ? "" : " (" + unchangedPictures + " saves did not change the picture)");
    }

    /** Writes {@code text}, times its first and full frames; returns 1 if the finished picture did not change. */
    private static int save(ViewWindow w, Path file, String text, BlockingQueue<long[]> shown, List<Double> first, List<Double> full)
            throws IOException, InterruptedException {
        int[] before = ViewWindowTest.pixels(ViewWindowTest.onEdt(() -> w.panel().snapshot()));
        long next = w.sceneVersion().number() + 1;
        shown.clear();
        long t0 = System.nanoTime();
        Files.writeString(file, text);
        long firstAt = -1, fullAt = -1;
        while (fullAt < 0) {
            long[] s = shown.poll(60, TimeUnit.SECONDS);
            if (s == null) throw new IllegalStateException("the save was never shown");
            if (s[0] != next) continue;
            if (firstAt < 0) firstAt = s[2];
            if (s[1] == 1) fullAt = s[2];
        }
        if (first != null) {
            first.add((firstAt - t0) / 1e6);
            full.add((fullAt - t0) / 1e6);
        }
        awaitLast(w, next);
        int[] after = ViewWindowTest.pixels(ViewWindowTest.onEdt(() -> w.panel().snapshot()));
        return java.util.Arrays.equals(before, after) ? 1 : 0;
    }

    private static void awaitLast(ViewWindow w, long version) throws InterruptedException {
        while (!ViewWindowTest.onEdt(() -> {
            var f = w.panel().frame();
            return f != null && f.last() && f.scene() == version && w.isLatest(f);
        })) Thread.sleep(5);
    }

    private static Camera turn(Camera c, double degrees) {
        double a = Math.toRadians(degrees);
        Vec3 d = c.direction();
        Vec3 r = new Vec3(d.x() * Math.cos(a) - d.z() * Math.sin(a), d.y(), d.x() * Math.sin(a) + d.z() * Math.cos(a));
        return Camera.looking(c.eye(), r).orElseThrow();
    }

    /** A grey sphere a third of the way from the eye to the scene's centre, lit by its own ambient term. */
    private static String sphereInView(Scene scene) {
        Camera c = scene.camera();
        var extent = SceneExtent.of(scene);
        double distance = extent.map(e -> e.centre().minus(c.eye()).length()).orElse(3.0);
        Vec3 p = c.eye().plus(c.direction().normalized().times(distance / 3));
        return "am 0.5 0.5 0.5\ndm 0.5 0.5 0.5\nrv 0\nvv " + ViewExport.number(p.x()) + " " + ViewExport.number(p.y()) + " "
                + ViewExport.number(p.z()) + " " + ViewExport.number(distance / 30) + " 0 0\nss 0\n";
    }

    private ReloadLatencyHarness() {}
}
