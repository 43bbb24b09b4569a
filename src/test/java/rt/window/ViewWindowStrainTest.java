package rt.window;

import static org.assertj.core.api.Assertions.assertThat;
import static org.junit.jupiter.api.Assumptions.assumeFalse;
import static rt.window.ViewWindowTest.onEdt;
import static rt.window.ViewWindowTest.pixels;

import java.awt.Dimension;
import java.awt.GraphicsEnvironment;
import java.awt.event.KeyEvent;
import java.io.IOException;
import java.io.OutputStream;
import java.io.PrintStream;
import java.lang.management.ManagementFactory;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.Random;
import java.util.concurrent.BlockingQueue;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.concurrent.TimeUnit;
import java.util.function.Supplier;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import rt.render.RenderOptions;
import rt.render.Renderer;
import rt.window.ProgressiveRenderer.Frame;

/**
 * The window under strain: 10⁴ random key presses, resizes and saves of its file (some
 * broken: an error, emptied, cut off mid-line, a model left open) against the live window,
 * checking that no exception escapes, that every frame reaching the screen belongs to the
 * latest request and the latest scene version (never to an abandoned view or file), that
 * after a full GC the heap is back within a few MB of where it started, and that the window
 * still answers within its latency targets (docs/window.md: first frame 100 ms, full frame
 * 0.5 s). Needs a display; skipped when headless. Prints its figures.
 */
class ViewWindowStrainTest {
    static final int OPERATIONS = 10_000;
    static final long HEAP_GROWTH_LIMIT = 4L << 20;
    static final double FIRST_FRAME_TARGET_MS = 100, FULL_FRAME_TARGET_MS = 500;
    private static final int[] KEYS = {KeyEvent.VK_LEFT, KeyEvent.VK_RIGHT, KeyEvent.VK_UP, KeyEvent.VK_DOWN, KeyEvent.VK_W,
        KeyEvent.VK_S, KeyEvent.VK_A, KeyEvent.VK_D, KeyEvent.VK_PAGE_UP, KeyEvent.VK_PAGE_DOWN, KeyEvent.VK_R,
        KeyEvent.VK_PLUS, KeyEvent.VK_MINUS};

    @TempDir Path dir;
    private ViewWindow w;
    private Thread.UncaughtExceptionHandler previousHandler;
    private final List<Throwable> escaped = new CopyOnWriteArrayList<>();
    private final Stderr err = new Stderr();
    // on the event thread only
    private final List<String> violations = new ArrayList<>();
    private long shownFrames, lastShownGeneration, lastShownScene;
    private final BlockingQueue<long[]> shownQueue = new LinkedBlockingQueue<>(); // generation, full?, nanos

    @AfterEach
    void close() {
        if (w != null) ViewWindow.onEventThread(w::close);
        if (previousHandler != null) Thread.setDefaultUncaughtExceptionHandler(previousHandler);
    }

    @Test
    void tenThousandKeysResizesAndSavesLeaveTheWindowCorrectLeanAndQuick() throws Exception {
        assumeFalse(GraphicsEnvironment.isHeadless(), "no display: run under Xvfb (DISPLAY set)");
        previousHandler = Thread.getDefaultUncaughtExceptionHandler();
        Thread.setDefaultUncaughtExceptionHandler((t, e) -> escaped.add(e));
        long started = System.nanoTime();
        Random random = new Random(12);
        Path file = Files.writeString(dir.resolve("scene.rts"), goodScene(random, false));
        w = ViewWindowReloadTest.open(List.of(file), RenderOptions.defaults().withSize(96, 72).withThreads(2), dir,
                new PrintStream(err, true, StandardCharsets.UTF_8));
        ViewWindow.onEventThread(() -> w.panel().addShownListener(this::checkShown));

        // warm up (class loading, JIT), then the baseline: heap and latency of an idle window
        storm(file, random, 500);
        String settledText = settleWithGoodSave(file, random);
        long heapBefore = usedHeapAfterGc();
        double[] latencyBefore = latency(15);

        long stormStart = System.nanoTime();
        int[] counts = storm(file, random, OPERATIONS);
        double stormSeconds = (System.nanoTime() - stormStart) / 1e9;
        long versionsAfterStorm = onEdt(() -> w.sceneVersion().number());
        assertThat(escaped).as("exceptions escaping any thread").isEmpty();
        assertThat(onEdt(() -> new ArrayList<>(violations))).as("frames shown that were not of the latest view and scene").isEmpty();

        // the last good save is what the window shows, exactly
        settledText = settleWithGoodSave(file, random);
        Frame last = onEdt(() -> w.panel().frame());
        int[] shown = pixels(onEdt(() -> w.panel().snapshot()));
        for (int i = 0; i < shown.length; i++) shown[i] &= 0xFFFFFF;
        int[] expected = new Renderer(SceneExtentTest.scene(settledText), RenderOptions.defaults().withThreads(2))
                .render(last.camera(), last.width(), last.height(), last.stage().samples(), () -> false, t -> {}).rgb();
        assertThat(Arrays.equals(shown, expected)).as("the window shows the last good save").isTrue();
        // and a broken save after it keeps that picture
        long good = onEdt(() -> w.sceneVersion().number());
        Files.writeString(file, settledText + "ss 999\n");
        await(() -> w.messages().rowCount() == 1 && w.messages().summaryText().contains("not shown"));
        assertThat(onEdt(() -> w.sceneVersion().number())).isEqualTo(good);
        Files.writeString(file, settledText);
        await(() -> w.layout().below() == null);

        long heapAfter = usedHeapAfterGc();
        double[] latencyAfter = latency(15);

        System.out.printf(Locale.ROOT, "strain: %d operations in %.1f s (%d keys, %d resizes, %d saves of which %d broken);"
                + " %d scene versions shown, %d saves not shown; %d frames painted%n", OPERATIONS, stormSeconds, counts[0], counts[1],
                counts[2], counts[3], versionsAfterStorm, err.notShown, onEdt(() -> shownFrames));
        System.out.printf(Locale.ROOT, "strain: heap after full GC %.1f MB before, %.1f MB after (%+.2f MB)%n", heapBefore / 1048576.0,
                heapAfter / 1048576.0, (heapAfter - heapBefore) / 1048576.0);
        System.out.printf(Locale.ROOT, "strain: key to first frame median %.1f ms before, %.1f ms after; to full frame %.1f ms before,"
                + " %.1f ms after; whole test %.1f s%n", latencyBefore[0], latencyAfter[0], latencyBefore[1], latencyAfter[1],
                (System.nanoTime() - started) / 1e9);

        assertThat(escaped).as("exceptions escaping any thread").isEmpty();
        assertThat(err.internalErrors).as("internal errors reported").isZero();
        assertThat(onEdt(() -> new ArrayList<>(violations))).as("frames shown that were not of the latest view and scene").isEmpty();
        assertThat(versionsAfterStorm).as("saves shown during the storm").isGreaterThan(5);
        assertThat(err.notShown).as("broken saves held back").isGreaterThan(3);
        assertThat(heapAfter - heapBefore).as("heap growth after a full GC").isLessThan(HEAP_GROWTH_LIMIT);
        assertThat(latencyAfter[0]).as("key to first frame, median ms").isLessThan(FIRST_FRAME_TARGET_MS);
        assertThat(latencyAfter[1]).as("key to full frame, median ms").isLessThan(FULL_FRAME_TARGET_MS);
    }

    /** At every frame's first paint (event thread): it must be of the latest request and scene version. */
    private void checkShown(Frame f, long nanos) {
        shownFrames++;
        if (!w.isLatest(f)) {
            violations.add("frame of request " + f.generation() + ", scene " + f.scene() + " shown after a newer request or scene"
                    + " (scene now " + w.sceneVersion().number() + ")");
        }
        if (f.generation() < lastShownGeneration || f.scene() < lastShownScene) {
            violations.add("frame of request " + f.generation() + ", scene " + f.scene() + " after one of " + lastShownGeneration
                    + ", scene " + lastShownScene);
        }
        lastShownGeneration = f.generation();
        lastShownScene = f.scene();
        shownQueue.offer(new long[] {f.generation(), f.stage().fullSize() && f.stage().samples() == 1 ? 1 : 0, nanos});
    }

    /** Random operations; returns counts of keys, resizes, saves and broken saves. */
    private int[] storm(Path file, Random random, int operations) throws Exception {
        int[] counts = new int[4];
        for (int i = 0; i < operations; i++) {
            int kind = random.nextInt(100);
            if (kind < 86) {
                int key = KEYS[random.nextInt(KEYS.length)];
                ViewWindow.onEventThread(() -> press(key));
                counts[0]++;
            } else if (kind < 91) {
                Dimension d = new Dimension(48 + random.nextInt(80), 36 + random.nextInt(60));
                ViewWindow.onEventThread(() -> {
                    w.panel().setPreferredSize(d);
                    w.frame().pack();
                });
                counts[1]++;
            } else {
                boolean broken = random.nextInt(4) == 0;
                save(file, broken ? brokenScene(random) : goodScene(random, random.nextInt(3) == 0), random.nextBoolean());
                counts[2]++;
                if (broken) counts[3]++;
            }
            // now and then a pause, long enough for a save to be read and a view to finish
            if (random.nextInt(100) == 0) Thread.sleep(random.nextInt(120));
        }
        return counts;
    }

    /** Saves a good scene and waits until its last stage is on screen; returns its text. */
    private String settleWithGoodSave(Path file, Random random) throws Exception {
        String text = goodScene(random, false);
        long before = onEdt(() -> w.sceneVersion().number());
        save(file, text, false);
        await(() -> {
            Frame f = w.panel().frame();
            return w.sceneVersion().number() > before && f != null && f.last() && w.isLatest(f)
                    && f.width() == w.panel().getWidth() && f.height() == w.panel().getHeight();
        });
        return text;
    }

    private static void save(Path file, String text, boolean byRename) throws IOException {
        if (!byRename) {
            Files.writeString(file, text);
            return;
        }
        Path tmp = Files.writeString(file.resolveSibling(".scene.rts.tmp"), text);
        Files.move(tmp, file, StandardCopyOption.REPLACE_EXISTING, StandardCopyOption.ATOMIC_MOVE);
    }

    /** One to four lit balls in front of the default camera; with {@code camera}, a camera line of its own. */
    static String goodScene(Random r, boolean camera) {
        StringBuilder s = new StringBuilder();
        int balls = 1 + r.nextInt(4);
        for (int i = 0; i < balls; i++) {
            s.append(String.format(Locale.ROOT, "dm %.2f %.2f %.2f%nvv %.2f %.2f -6 %.2f 0 0%nss %d%n", r.nextDouble(), r.nextDouble(),
                    r.nextDouble(), r.nextDouble() * 4 - 2, r.nextDouble() * 2 - 1, 0.3 + r.nextDouble(), i));
        }
        s.append(String.format(Locale.ROOT, "vv 5 5 5 0 0 0%npl %d %.2f%n", balls, 0.3 + r.nextDouble() * 0.7));
        if (camera) s.append(String.format(Locale.ROOT, "vv %.2f 0 %.2f 0 0 -1%ncc %d%n", r.nextDouble() - 0.5, r.nextDouble(), balls + 1));
        return s.toString();
    }

    static String brokenScene(Random r) {
        String good = goodScene(r, false);
        return switch (r.nextInt(4)) {
            case 0 -> good + "ss 99\n";                                 // an error
            case 1 -> "";                                               // emptied
            case 2 -> good.substring(0, r.nextInt(good.length()));      // cut off (may or may not be broken)
            default -> "so m\n" + good;                                 // a model left open
        };
    }

    private void press(int key) {
        var p = w.panel();
        p.dispatchEvent(new KeyEvent(p, KeyEvent.KEY_PRESSED, System.currentTimeMillis(), 0, key, KeyEvent.CHAR_UNDEFINED));
        p.dispatchEvent(new KeyEvent(p, KeyEvent.KEY_RELEASED, System.currentTimeMillis(), 0, key, KeyEvent.CHAR_UNDEFINED));
    }

    /** Medians over {@code n} presses of key to first frame and key to full-resolution frame, ms; each press once the last is full. */
    private double[] latency(int n) throws InterruptedException {
        List<Double> first = new ArrayList<>(), full = new ArrayList<>();
        for (int i = 0; i < n; i++) {
            int key = i % 2 == 0 ? KeyEvent.VK_RIGHT : KeyEvent.VK_LEFT;
            long[] sent = new long[2];
            shownQueue.clear();
            ViewWindow.onEventThread(() -> {
                sent[1] = w.panel().frame().generation() + 1; // the request the key makes
                sent[0] = System.nanoTime();
                press(key);
            });
            boolean firstSeen = false;
            for (long[] s; ; ) {
                s = shownQueue.poll(30, TimeUnit.SECONDS);
                assertThat(s).as("a frame of the new view").isNotNull();
                if (s[0] != sent[1]) continue;
                if (!firstSeen) {
                    firstSeen = true;
                    first.add((s[2] - sent[0]) / 1e6);
                }
                if (s[1] == 1) {
                    full.add((s[2] - sent[0]) / 1e6);
                    break;
                }
            }
        }
        return new double[] {WindowLatencyHarness.median(first), WindowLatencyHarness.median(full)};
    }

    private static long usedHeapAfterGc() throws InterruptedException {
        long used = Long.MAX_VALUE;
        for (int i = 0; i < 4; i++) {
            System.gc();
            Thread.sleep(100);
            used = Math.min(used, ManagementFactory.getMemoryMXBean().getHeapMemoryUsage().getUsed());
        }
        return used;
    }

    private void await(Supplier<Boolean> condition) throws InterruptedException {
        long end = System.nanoTime() + 60_000_000_000L;
        while (!onEdt(condition)) {
            if (System.nanoTime() > end) throw new AssertionError("the window never got there");
            Thread.sleep(10);
        }
    }

    /** Standard error, counted line by line and not kept (a kept log would itself grow the heap). */
    static final class Stderr extends OutputStream {
        private final StringBuilder line = new StringBuilder();
        volatile int notShown, internalErrors;

        @Override
        public synchronized void write(int b) {
            if (b != '\n') {
                line.append((char) b);
                return;
            }
            String s = line.toString();
            if (s.contains("this save is not shown")) notShown++;
            if (s.contains("internal error")) internalErrors++;
            line.setLength(0);
        }
    }
}
