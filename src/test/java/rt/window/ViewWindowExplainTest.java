package rt.window;

import static org.assertj.core.api.Assertions.assertThat;
import static org.junit.jupiter.api.Assumptions.assumeFalse;
import static rt.window.ViewWindowTest.onEdt;

import java.awt.GraphicsEnvironment;
import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import java.awt.event.MouseEvent;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.function.Supplier;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import rt.explain.PixelExplanation;
import rt.parse.SceneReader;
import rt.render.Image;
import rt.render.Mode;
import rt.render.RenderOptions;
import rt.render.Renderer;
import rt.scene.Camera;
import rt.scene.Scene;

/**
 * A click on the picture explains that pixel beside it (issue 11 item 3), and the
 * explanation follows the view (a turn) and the file (a save): each time it is the pixel
 * that a PNG of the view on screen has there. Needs a display; skipped when headless.
 */
class ViewWindowExplainTest {
    @TempDir Path dir;
    private Path file;
    private final ByteArrayOutputStream err = new ByteArrayOutputStream();
    private ViewWindow w;

    private void open(RenderOptions options) throws IOException {
        assumeFalse(GraphicsEnvironment.isHeadless(), "no display: run under Xvfb (DISPLAY set)");
        file = Files.writeString(dir.resolve("scene.rts"), ViewWindowReloadTest.ball(0.8));
        w = ViewWindowReloadTest.open(List.of(file), options, dir, new PrintStream(err, true, StandardCharsets.UTF_8));
    }

    @BeforeEach
    void headless() {
        assumeFalse(GraphicsEnvironment.isHeadless(), "no display: run under Xvfb (DISPLAY set)");
    }

    @AfterEach
    void close() {
        if (w != null) ViewWindow.onEventThread(w::close);
    }

    @Test
    void aClickExplainsThePixelBesideThePictureAndTheExplanationFollowsTheViewAndTheFile() throws Exception {
        RenderOptions options = RenderOptions.defaults().withSize(160, 120).withThreads(2);
        open(options);
        await("the first picture", () -> w.panel().frame() != null && w.panel().frame().last());
        java.awt.Dimension before = onEdt(() -> w.panel().getSize());
        click(80, 60); // the ball's middle
        PixelExplanation first = explained(80, 60, 1);
        assertThat(onEdt(() -> w.layout().beside())).isSameAs(onEdt(() -> w.explainPanel()));
        assertThat(onEdt(() -> w.panel().getSize())).isEqualTo(before); // the window grew; the view kept its size
        assertThat(first.samples().get(0).ray().hit().surface().type()).isEqualTo("ss");
        assertThat(onEdt(() -> w.explainPanel().heading())).contains("pixel (80, 60) = (", "ss " + file + ":2");
        await("the title", () -> w.frame().getTitle().contains("pixel (80, 60) = (") && w.frame().getTitle().contains(file + ":2"));
        assertThat(onEdt(() -> w.explainPanel().explanation())).contains("primary ray", "light pl " + file + ":4");
        assertThat(first.rgb()).isEqualTo(png(1, 80, 60));

        press(KeyEvent.VK_RIGHT); // the view turns: the same place of the window is explained again, for this view
        PixelExplanation turned = explained(80, 60, 1);
        assertThat(turned.rgb()).isEqualTo(png(1, 80, 60));
        assertThat(turned.samples().get(0).ray().direction()).isNotEqualTo(first.samples().get(0).ray().direction());

        Files.writeString(file, ViewWindowReloadTest.ball(0.3)); // a save: a dimmer light
        PixelExplanation dimmer = explained(80, 60, 2);
        assertThat(dimmer.rgb()).isEqualTo(png(2, 80, 60)).isNotEqualTo(turned.rgb());

        ViewWindow.onEventThread(() -> clickClose());
        await("the panel closed", () -> w.layout().beside() == null && !w.frame().getTitle().contains("pixel ("));
    }

    @Test
    void inPreciseModeWithSeveralSamplesTheExplanationIsThePngsPixel() throws Exception {
        RenderOptions options = RenderOptions.defaults().withSize(160, 120).withThreads(2).withSamples(4).withMode(Mode.PRECISE);
        open(options);
        await("the first picture", () -> w.panel().frame() != null);
        click(88, 57); // the ball's edge, where the samples differ
        PixelExplanation e = explained(88, 57, 1);
        assertThat(e.samples()).hasSize(4);
        assertThat(e.mode()).isEqualTo(Mode.PRECISE);
        assertThat(e.rgb()).isEqualTo(png(1, 88, 57));
    }

    /** Waits for the panel to show pixel (x, y) of the view now requested, of scene version {@code version}. */
    private PixelExplanation explained(int x, int y, long version) throws InterruptedException {
        await("pixel (" + x + ", " + y + ") explained for scene " + version, () -> {
            PixelExplanation e = w.explainPanel().shown();
            return w.sceneVersion().number() == version && e != null && e.x() == x && e.y() == y
                    && e.samples().get(0).ray().direction().equals(primaryDirection(x, y));
        });
        return onEdt(() -> w.explainPanel().shown());
    }

    /** The direction of the camera ray through the middle of pixel (x, y) of the view now. */
    private rt.math.Vec3 primaryDirection(int x, int y) {
        Camera c = w.navigation().camera();
        int width = w.panel().getWidth(), height = w.panel().getHeight();
        double px = (double) x / width - 0.5, py = -((double) height / width) * ((double) y / height - 0.5);
        PixelExplanation e = w.explainPanel().shown();
        if (e.samplesPerPixel() > 1) return e.samples().get(0).ray().direction(); // jittered: not checked here
        return new rt.math.Vec3(px * c.u().x() + py * c.v().x() - Camera.FOCAL_DISTANCE * c.w().x(),
                px * c.u().y() + py * c.v().y() - Camera.FOCAL_DISTANCE * c.w().y(),
                px * c.u().z() + py * c.v().z() - Camera.FOCAL_DISTANCE * c.w().z());
    }

    /** Pixel (x, y) of a PNG of the view on screen, rendered apart from the window from the file as it is. */
    private int png(long version, int x, int y) throws IOException {
        Scene s = SceneReader.read(Files.readString(file)).scene();
        Camera c = onEdt(() -> w.navigation().camera());
        int width = onEdt(() -> w.panel().getWidth()), height = onEdt(() -> w.panel().getHeight());
        RenderOptions o = onEdt(() -> w.sceneVersion().renderer().options());
        Image image = new Renderer(s, o).render(c, width, height, o.samples(), () -> false, t -> {});
        return image.get(x, y);
    }

    private void click(int x, int y) {
        ViewWindow.onEventThread(() -> {
            var p = w.panel();
            long now = System.currentTimeMillis();
            p.dispatchEvent(new MouseEvent(p, MouseEvent.MOUSE_PRESSED, now, InputEvent.BUTTON1_DOWN_MASK, x, y, 1, false, MouseEvent.BUTTON1));
            p.dispatchEvent(new MouseEvent(p, MouseEvent.MOUSE_RELEASED, now, 0, x, y, 1, false, MouseEvent.BUTTON1));
        });
    }

    private void clickClose() {
        for (java.awt.Component c : allComponents(w.explainPanel())) {
            if (c instanceof javax.swing.JButton b && b.getText().equals("Close")) b.doClick();
        }
    }

    private static List<java.awt.Component> allComponents(java.awt.Container c) {
        List<java.awt.Component> out = new java.util.ArrayList<>();
        for (java.awt.Component k : c.getComponents()) {
            out.add(k);
            if (k instanceof java.awt.Container inner) out.addAll(allComponents(inner));
        }
        return out;
    }

    private void press(int key) {
        ViewWindow.onEventThread(() -> {
            var p = w.panel();
            p.dispatchEvent(new KeyEvent(p, KeyEvent.KEY_PRESSED, System.currentTimeMillis(), 0, key, KeyEvent.CHAR_UNDEFINED));
            p.dispatchEvent(new KeyEvent(p, KeyEvent.KEY_RELEASED, System.currentTimeMillis(), 0, key, KeyEvent.CHAR_UNDEFINED));
        });
    }

    private void await(String what, Supplier<Boolean> condition) throws InterruptedException {
        long end = System.nanoTime() + 60_000_000_000L;
        while (!onEdt(condition)) {
            if (System.nanoTime() > end) throw new AssertionError("never saw " + what + "; stderr: " + err);
            Thread.sleep(20);
        }
    }
}
