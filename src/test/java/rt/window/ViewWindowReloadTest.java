package rt.window;

import static org.assertj.core.api.Assertions.assertThat;
import static org.junit.jupiter.api.Assumptions.assumeFalse;
import static rt.window.ViewWindowTest.ballCentroidAndArea;
import static rt.window.ViewWindowTest.onEdt;
import static rt.window.ViewWindowTest.pixels;

import java.awt.GraphicsEnvironment;
import java.awt.Rectangle;
import java.awt.Toolkit;
import java.awt.datatransfer.DataFlavor;
import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import java.awt.event.MouseEvent;
import java.awt.image.BufferedImage;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.util.List;
import java.util.function.Supplier;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import rt.parse.ReadResult;
import rt.parse.SceneReader;
import rt.parse.SourceInput;
import rt.render.RenderOptions;
import rt.scene.Camera;
import rt.watch.Snapshot;
import rt.window.ProgressiveRenderer.Frame;

/**
 * The window following its file: saves from outside (written in place, or renamed over it)
 * reach the picture, broken ones do not and are listed. Needs a display; skipped when headless.
 */
class ViewWindowReloadTest {
    /** The ball of {@link ViewWindowTest#BALL}, lit by one light of intensity {@code light}. */
    static String ball(double light) {
        return "vv 0 0 -6 1 0 0\nss 0\nvv 5 5 5 0 0 0\npl 1 " + light + "\n";
    }

    @TempDir Path dir;
    private Path file;
    private final ByteArrayOutputStream err = new ByteArrayOutputStream();
    private ViewWindow w;

    @BeforeEach
    void open() throws Exception {
        assumeFalse(GraphicsEnvironment.isHeadless(), "no display: run under Xvfb (DISPLAY set)");
        file = Files.writeString(dir.resolve("scene.rts"), ball(0.8));
        w = open(List.of(file), RenderOptions.defaults().withSize(160, 120).withThreads(2), dir,
                new PrintStream(err, true, StandardCharsets.UTF_8));
    }

    /** Opens the window on the files as {@code rt --window FILE...} does. */
    static ViewWindow open(List<Path> files, RenderOptions options, Path saveDir, PrintStream err) throws IOException {
        Snapshot s = Snapshot.read(files);
        ReadResult first;
        try (SourceInput in = SourceInput.of(s.names(), s.streams())) {
            first = SceneReader.read(in);
        }
        return ViewWindow.open(s, first, options, false, saveDir, new PrintStream(java.io.OutputStream.nullOutputStream()), err);
    }

    @AfterEach
    void close() {
        if (w != null) ViewWindow.onEventThread(w::close);
    }

    @Test
    void aSaveIsRenderedFromTheViewTheUserMovedTo() throws Exception {
        BufferedImage first = settled(1);
        press(KeyEvent.VK_RIGHT);
        BufferedImage turned = settled(1);
        Camera moved = onEdt(() -> w.navigation().camera());
        Files.writeString(file, ball(0.3)); // dimmer light, same camera line
        BufferedImage dimmer = settled(2);
        assertThat(onEdt(() -> w.navigation().camera())).isEqualTo(moved);
        assertThat(onEdt(() -> w.panel().frame().camera())).isEqualTo(moved);
        double[] before = ballCentroidAndArea(turned), after = ballCentroidAndArea(dimmer);
        assertThat(after[0]).isCloseTo(before[0], org.assertj.core.data.Offset.offset(1.0));
        assertThat(brightness(dimmer)).isLessThan(brightness(turned) * 0.8);
        assertThat(pixels(dimmer)).isNotEqualTo(pixels(first));
        assertThat(err.toString(StandardCharsets.UTF_8)).contains(file + " changed: reading the scene again");
    }

    @Test
    void aSaveWhoseCameraLineChangedShowsThatCamera() throws Exception {
        settled(1);
        press(KeyEvent.VK_RIGHT);
        settled(1);
        Path tmp = Files.writeString(dir.resolve(".scene.rts.tmp"), ball(0.8) + "vv 0 0 2 0 0 -1\ncc 2\n");
        Files.move(tmp, file, StandardCopyOption.REPLACE_EXISTING, StandardCopyOption.ATOMIC_MOVE); // an editor's save
        settled(2);
        Camera c = onEdt(() -> w.navigation().camera());
        assertThat(c.eye().z()).isEqualTo(2.0);
        assertThat(c).isEqualTo(onEdt(() -> w.sceneVersion().camera()));
    }

    @Test
    void aBrokenSaveKeepsThePictureListsTheMessagesAndTheNextGoodSaveIsShown() throws Exception {
        BufferedImage good = settled(1);
        java.awt.Dimension window = onEdt(() -> w.frame().getSize());
        Files.writeString(file, ball(0.3) + "ss 7\n");
        await("the messages", () -> w.layout().below() != null && w.messages().rowCount() == 1);
        assertThat(onEdt(() -> w.messages().summaryText())).contains("not shown", "1 error", "had none");
        assertThat(onEdt(() -> w.frame().getTitle())).contains("save not shown: 1 error");
        Thread.sleep(3 * rt.watch.FileWatcher.POLL_MILLIS);
        assertThat(onEdt(() -> w.sceneVersion().number())).isEqualTo(1);
        assertThat(pixels(settled(1))).isEqualTo(pixels(good)); // same picture, same size: the window grew instead
        await("the window grown for the messages", () -> w.frame().getHeight() > window.height); // the X server confirms later
        assertThat(err.toString(StandardCharsets.UTF_8)).contains(file + ":5: error: ss: vertex index 7", "not shown");

        Files.writeString(file, ball(0.3));
        BufferedImage fixed = settled(2);
        assertThat(brightness(fixed)).isLessThan(brightness(good) * 0.8);
        assertThat(onEdt(() -> w.layout().below())).isNull();
        assertThat(onEdt(() -> w.frame().getTitle())).doesNotContain("error", "not shown");
        await("the window back to its size", () -> w.frame().getSize().equals(window));
    }

    @Test
    void aFileRemovedAndWrittenAgainIsListedThenShown() throws Exception {
        settled(1);
        Files.delete(file);
        await("the message", () -> w.messages().rowCount() == 1 && w.messages().summaryText().contains("cannot be read"));
        Files.writeString(file, ball(0.5));
        settled(2);
        assertThat(onEdt(() -> w.layout().below())).isNull();
    }

    @Test
    void warningsAreShownWithTheSceneAndAClickCopiesTheirPlaceAndShowsTheLine() throws Exception {
        settled(1);
        Files.writeString(file, ball(0.3) + "bogus 1 2\nsm 1 1 1 500\n");
        settled(2);
        await("the messages", () -> w.messages().rowCount() == 2);
        assertThat(onEdt(() -> w.frame().getTitle())).startsWith("rt | 2 warnings | ").doesNotContain("not shown");
        ViewWindow.onEventThread(() -> {
            var list = w.messages().messageList();
            Rectangle row = list.getCellBounds(1, 1);
            list.dispatchEvent(new MouseEvent(list, MouseEvent.MOUSE_PRESSED, System.currentTimeMillis(), InputEvent.BUTTON1_DOWN_MASK,
                    row.x + 5, row.y + row.height / 2, 1, false, MouseEvent.BUTTON1));
        });
        assertThat(onEdt(() -> w.messages().detailText())).contains(file + ":6: warning: sm:", "line: sm 1 1 1 500",
                "copied " + file + ":6");
        assertThat(Toolkit.getDefaultToolkit().getSystemClipboard().getData(DataFlavor.stringFlavor)).isEqualTo(file + ":6");
        // the keys still move the view
        Camera before = onEdt(() -> w.navigation().camera());
        press(KeyEvent.VK_LEFT);
        assertThat(onEdt(() -> w.navigation().camera())).isNotEqualTo(before);
    }

    @Test
    void rapidSavesCoalesceAndTheLastOneIsShown() throws Exception {
        settled(1);
        for (int i = 1; i <= 20; i++) {
            Files.writeString(file, ball(0.8 - i * 0.03));
            Thread.sleep(3);
        }
        await("the last save", () -> w.panel().frame() != null && w.panel().frame().last()
                && w.panel().frame().scene() == w.sceneVersion().number() && w.sceneVersion().number() > 1);
        Thread.sleep(3 * rt.watch.FileWatcher.POLL_MILLIS);
        long versions = onEdt(() -> w.sceneVersion().number());
        assertThat(versions).as("20 saves 3 ms apart").isBetween(2L, 8L);
        BufferedImage last = settled(versions);
        var expected = new rt.render.Renderer(SceneExtentTest.scene(ball(0.8 - 20 * 0.03)), RenderOptions.defaults().withThreads(2))
                .render(onEdt(() -> w.navigation().camera()), 160, 120, 16, () -> false, t -> {});
        int[] shown = pixels(last);
        for (int i = 0; i < shown.length; i++) shown[i] &= 0xFFFFFF;
        assertThat(java.util.Arrays.equals(shown, expected.rgb())).as("the picture is of the last save").isTrue();
    }

    /** Waits until the last stage of scene version {@code version} is on screen at the current view. */
    private BufferedImage settled(long version) throws Exception {
        long end = System.nanoTime() + 60_000_000_000L;
        while (System.nanoTime() < end) {
            BufferedImage shown = onEdt(() -> {
                Frame f = w.panel().frame();
                boolean done = f != null && f.last() && f.scene() == version && f.camera().equals(w.navigation().camera())
                        && f.width() == w.panel().getWidth() && f.height() == w.panel().getHeight();
                return done ? w.panel().snapshot() : null;
            });
            if (shown != null) return shown;
            Thread.sleep(20);
        }
        throw new AssertionError("scene version " + version + " never finished; stderr: " + err);
    }

    private void await(String what, Supplier<Boolean> condition) throws InterruptedException {
        long end = System.nanoTime() + 30_000_000_000L;
        while (!onEdt(condition)) {
            if (System.nanoTime() > end) throw new AssertionError("never saw " + what + "; stderr: " + err);
            Thread.sleep(20);
        }
    }

    private void press(int key) {
        ViewWindow.onEventThread(() -> {
            var p = w.panel();
            p.dispatchEvent(new KeyEvent(p, KeyEvent.KEY_PRESSED, System.currentTimeMillis(), 0, key, KeyEvent.CHAR_UNDEFINED));
            p.dispatchEvent(new KeyEvent(p, KeyEvent.KEY_RELEASED, System.currentTimeMillis(), 0, key, KeyEvent.CHAR_UNDEFINED));
        });
    }

    static double brightness(BufferedImage img) {
        long sum = 0;
        for (int rgb : pixels(img)) sum += ((rgb >> 16) & 255) + ((rgb >> 8) & 255) + (rgb & 255);
        return sum / (double) (img.getWidth() * img.getHeight());
    }
}
