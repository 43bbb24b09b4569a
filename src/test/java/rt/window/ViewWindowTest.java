package rt.window;

import static org.assertj.core.api.Assertions.assertThat;
import static org.junit.jupiter.api.Assumptions.assumeFalse;

import java.awt.GraphicsEnvironment;
import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import java.awt.image.BufferedImage;
import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.atomic.AtomicReference;
import java.util.function.Supplier;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import rt.render.RenderOptions;
import rt.scene.Scene;
import rt.window.ProgressiveRenderer.Frame;

/**
 * The real window, driven by key events, read back from what it paints. Needs a display
 * (run under Xvfb, as .ci/run does); skipped when headless.
 */
class ViewWindowTest {
    /** A lit ball straight ahead of the default camera, on black. */
    static final String BALL = """
            vv 0 0 -6 1 0 0
            ss 0
            vv 5 5 5 0 0 0
            pl 1 0.8
            """;

    @TempDir Path dir;
    private final ByteArrayOutputStream out = new ByteArrayOutputStream(), err = new ByteArrayOutputStream();
    private ViewWindow w;

    @BeforeEach
    void open() throws Exception {
        assumeFalse(GraphicsEnvironment.isHeadless(), "no display: run under Xvfb (DISPLAY set)");
        Scene scene = SceneExtentTest.scene(BALL);
        w = ViewWindow.open(scene, RenderOptions.defaults().withSize(160, 120).withThreads(2), dir,
                new PrintStream(out, true, StandardCharsets.UTF_8), new PrintStream(err, true, StandardCharsets.UTF_8));
    }

    @AfterEach
    void close() {
        if (w != null) ViewWindow.onEventThread(w::close);
    }

    @Test
    void keysMoveTheViewAndResetBringsBackTheFirstFrame() throws Exception {
        BufferedImage first = settled();
        assertThat(first.getWidth()).isEqualTo(160);
        double[] ball = ballCentroidAndArea(first);
        assertThat(ball[0]).isCloseTo(80, org.assertj.core.data.Offset.offset(2.0));
        assertThat(onEdt(() -> w.frame().getTitle())).contains("16 spp done", "160x120", "full frame", "step 0.300");

        press(KeyEvent.VK_RIGHT, 0);
        double[] turned = ballCentroidAndArea(settled());
        // 5° right: the ball's centre moves left by tan 5° / tan 30° · 80 px ≈ 12 px
        assertThat(turned[0]).isBetween(ball[0] - 15, ball[0] - 9);

        press(KeyEvent.VK_R, 0);
        assertThat(pixels(settled())).isEqualTo(pixels(first));

        press(KeyEvent.VK_W, 0);
        assertThat(ballCentroidAndArea(settled())[2]).isGreaterThan(ball[2] * 1.05); // closer: bigger

        press(KeyEvent.VK_UP, 0);
        assertThat(ballCentroidAndArea(settled())[1]).isGreaterThan(ball[1] + 10); // looking up: the ball sinks
    }

    @Test
    void aKeyPressAbandonsTheFrameInProgressAndItIsNeverShown() throws Exception {
        settled();
        java.util.List<Long> shown = new java.util.concurrent.CopyOnWriteArrayList<>();
        long before = onEdt(() -> {
            w.panel().addShownListener((f, t) -> shown.add(f.generation()));
            return w.panel().frame().generation();
        });
        ViewWindow.onEventThread(() -> {
            press(KeyEvent.VK_LEFT, 0); // requested, then at once replaced:
            press(KeyEvent.VK_D, 0);
        });
        double[] moved = ballCentroidAndArea(settled());
        assertThat(shown).isNotEmpty().allMatch(g -> g == before + 2); // no frame of the abandoned view
        // 5° left moves the ball ≈ 12 px right; a step of 0.3 (6/20) right moves it 0.3/6 · √3/2 · 160 ≈ 7 px back
        assertThat(moved[0]).isBetween(82.0, 89.0);
    }

    @Test
    void resizingRendersAtTheNewSize() throws Exception {
        settled();
        onEdt(() -> {
            w.panel().setPreferredSize(new java.awt.Dimension(200, 90));
            w.frame().pack();
            return null;
        });
        BufferedImage big = settled();
        assertThat(big.getWidth()).isEqualTo(200);
        assertThat(big.getHeight()).isEqualTo(90);
        assertThat(onEdt(() -> w.panel().frame().image().width())).isEqualTo(200);
    }

    @Test
    void ctrlSSavesThePngAndPrintsTheSceneLinesAndEscapeCloses() throws Exception {
        settled();
        press(KeyEvent.VK_D, 0);
        settled();
        press(KeyEvent.VK_S, InputEvent.CTRL_DOWN_MASK);
        Path png = dir.resolve("rt-view-1.png");
        assertThat(png).exists();
        BufferedImage saved = javax.imageio.ImageIO.read(png.toFile());
        assertThat(pixels(saved)).isEqualTo(pixels(settled()));
        String lines = out.toString(StandardCharsets.UTF_8);
        assertThat(lines).contains("## view of rt-view-1.png", "rv 0\nvv ", "cc 0");
        assertThat(err.toString(StandardCharsets.UTF_8)).contains("saved", png.toString());
        assertThat(onEdt(() -> w.frame().getTitle())).contains("saved rt-view-1.png");
        assertThat(Files.exists(dir.resolve("rt-view-2.png"))).isFalse();

        press(KeyEvent.VK_ESCAPE, 0);
        long end = System.nanoTime() + 5_000_000_000L;
        while (!w.isClosed() && System.nanoTime() < end) Thread.sleep(10);
        assertThat(w.isClosed()).isTrue();
        assertThat(onEdt(() -> w.frame().isDisplayable())).isFalse();
    }

    /** Sends a key press to the view, as the keyboard would, and waits until it is handled. */
    private void press(int key, int modifiers) {
        Runnable r = () -> {
            var panel = w.panel();
            panel.dispatchEvent(new KeyEvent(panel, KeyEvent.KEY_PRESSED, System.currentTimeMillis(), modifiers, key,
                    KeyEvent.CHAR_UNDEFINED));
            panel.dispatchEvent(new KeyEvent(panel, KeyEvent.KEY_RELEASED, System.currentTimeMillis(), modifiers, key,
                    KeyEvent.CHAR_UNDEFINED));
        };
        if (javax.swing.SwingUtilities.isEventDispatchThread()) r.run();
        else ViewWindow.onEventThread(r);
    }

    /** Waits until the last stage of the latest view is on screen, and returns what the window shows. */
    private BufferedImage settled() throws Exception {
        long end = System.nanoTime() + 60_000_000_000L;
        while (System.nanoTime() < end) {
            BufferedImage shown = onEdt(() -> {
                Frame f = w.panel().frame();
                boolean done = f != null && f.last() && f.camera().equals(w.navigation().camera())
                        && f.width() == w.panel().getWidth() && f.height() == w.panel().getHeight();
                return done ? w.panel().snapshot() : null;
            });
            if (shown != null) return shown;
            Thread.sleep(20);
        }
        throw new AssertionError("the window never finished its view");
    }

    /** x, y of the centroid and the area of the lit pixels. */
    static double[] ballCentroidAndArea(BufferedImage img) {
        double sx = 0, sy = 0, n = 0;
        for (int y = 0; y < img.getHeight(); y++) {
            for (int x = 0; x < img.getWidth(); x++) {
                int rgb = img.getRGB(x, y);
                if (((rgb >> 16) & 255) + ((rgb >> 8) & 255) + (rgb & 255) > 60) {
                    sx += x;
                    sy += y;
                    n++;
                }
            }
        }
        assertThat(n).as("lit pixels").isGreaterThan(20);
        return new double[] {sx / n, sy / n, n};
    }

    static int[] pixels(BufferedImage img) {
        return img.getRGB(0, 0, img.getWidth(), img.getHeight(), null, 0, img.getWidth());
    }

    static <T> T onEdt(Supplier<T> s) {
        AtomicReference<T> r = new AtomicReference<>();
        ViewWindow.onEventThread(() -> r.set(s.get()));
        return r.get();
    }
}
