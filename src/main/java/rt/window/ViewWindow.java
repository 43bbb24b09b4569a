package rt.window;

import java.awt.event.ComponentAdapter;
import java.awt.event.ComponentEvent;
import java.awt.event.WindowAdapter;
import java.awt.event.WindowEvent;
import java.io.IOException;
import java.io.PrintStream;
import java.lang.reflect.InvocationTargetException;
import java.nio.file.Path;
import java.util.Locale;
import java.util.concurrent.CountDownLatch;
import javax.swing.JFrame;
import javax.swing.SwingUtilities;
import javax.swing.WindowConstants;
import rt.render.Image;
import rt.render.RenderOptions;
import rt.render.Renderer;
import rt.scene.Camera;
import rt.scene.Scene;
import rt.window.ProgressiveRenderer.Frame;

/**
 * {@code rt --window}: a Swing window that shows the scene from a camera the keys move,
 * rendered progressively by a {@link ProgressiveRenderer}. All state but the latch lives on
 * the event dispatch thread. With {@code -Drt.window.timings=true} every shown frame's
 * latency (request to painted) goes to standard error.
 */
public final class ViewWindow {
    private final JFrame window;
    private final ViewPanel panel;
    private final Navigation nav;
    private final ProgressiveRenderer progressive;
    private final Path saveDir;
    private final PrintStream out, err;
    private final boolean logTimings = Boolean.getBoolean("rt.window.timings");
    private final CountDownLatch closed = new CountDownLatch(1);
    private Camera requested;
    private int requestedWidth, requestedHeight;
    private long lastFullMillis = -1;
    private String note = "";

    private ViewWindow(Scene scene, Renderer renderer, Path saveDir, PrintStream out, PrintStream err) {
        RenderOptions o = renderer.options();
        this.saveDir = saveDir;
        this.out = out;
        this.err = err;
        nav = new Navigation(scene.camera(), SceneExtent.defaultStep(scene.camera(), SceneExtent.of(scene)));
        panel = new ViewPanel(o.width(), o.height());
        progressive = new ProgressiveRenderer(renderer, ProgressiveRenderer.defaultStages(o.samples()), this::deliver);
        panel.addShownListener(this::shown);
        window = new JFrame("rt");
        window.setDefaultCloseOperation(WindowConstants.DISPOSE_ON_CLOSE);
        window.add(panel);
        KeyBindings.install(panel, this);
        panel.addComponentListener(new ComponentAdapter() {
            @Override
            public void componentResized(ComponentEvent e) { requestRender(); }
        });
        window.addWindowListener(new WindowAdapter() {
            @Override
            public void windowClosed(WindowEvent e) {
                progressive.close();
                closed.countDown();
            }
        });
        window.pack();
        window.setLocationRelativeTo(null);
        window.setVisible(true);
        panel.requestFocusInWindow();
        requestRender();
    }

    /** Opens the window and returns once the user has closed it. Throws {@link java.awt.HeadlessException} without a display. */
    public static void showAndWait(Scene scene, RenderOptions options, Path saveDir, PrintStream out, PrintStream err)
            throws InterruptedException {
        // a bug in a render thread or a key action: one line, no stack trace (RT_DEBUG=1 shows it)
        Thread.setDefaultUncaughtExceptionHandler((t, e) -> {
            err.println("rt: internal error in the window (" + t.getName() + "): " + e + " (please report it, with the scene)");
            if (System.getenv("RT_DEBUG") != null) e.printStackTrace(err);
        });
        ViewWindow w = open(scene, options, saveDir, out, err);
        w.closed.await();
    }

    /** Opens the window (call from any thread but the event thread) and returns it. */
    static ViewWindow open(Scene scene, RenderOptions options, Path saveDir, PrintStream out, PrintStream err) {
        Renderer renderer = new Renderer(scene, options); // compiled once, re-used for every view
        ViewWindow[] made = new ViewWindow[1];
        onEventThread(() -> made[0] = new ViewWindow(scene, renderer, saveDir, out, err));
        return made[0];
    }

    static void onEventThread(Runnable r) {
        try {
            SwingUtilities.invokeAndWait(r);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IllegalStateException("interrupted while opening the window", e);
        } catch (InvocationTargetException e) {
            if (e.getCause() instanceof RuntimeException re) throw re;
            if (e.getCause() instanceof Error er) throw er;
            throw new IllegalStateException(e.getCause());
        }
    }

    Navigation navigation() { return nav; }
    ViewPanel panel() { return panel; }
    JFrame frame() { return window; }

    /** From a render thread: show the frame, unless a newer view was asked for meanwhile. */
    private void deliver(Frame f) {
        SwingUtilities.invokeLater(() -> {
            if (progressive.isCurrent(f)) panel.show(f);
        });
    }

    /** Applies a camera change and renders the new view, abandoning the frame in progress. */
    void navigate(Runnable change) {
        change.run();
        note = "";
        requestRender();
    }

    void changeStep(Runnable change) {
        change.run();
        updateTitle();
    }

    void close() { window.dispose(); }

    boolean isClosed() { return closed.getCount() == 0; }

    private void requestRender() {
        int w = panel.getWidth(), h = panel.getHeight();
        if (w < 1 || h < 1) return;
        Camera c = nav.camera();
        if (c.equals(requested) && w == requestedWidth && h == requestedHeight) return;
        requested = c;
        requestedWidth = w;
        requestedHeight = h;
        progressive.request(c, w, h);
        updateTitle();
    }

    private void shown(Frame f, long shownNanos) {
        double ms = (shownNanos - f.requestNanos()) / 1e6;
        if (f.stage().fullSize() && f.stage().samples() == 1) lastFullMillis = Math.round(ms);
        if (logTimings) {
            err.printf(Locale.ROOT, "rt: window: view %d %s %dx%d shown %.1f ms after the request (render %.1f ms)%n",
                    f.generation(), f.stage().label(), f.image().width(), f.image().height(), ms, f.renderNanos() / 1e6);
        }
        updateTitle();
    }

    private void updateTitle() {
        Frame f = panel.frame();
        boolean current = f != null && f.camera().equals(requested) && f.width() == requestedWidth && f.height() == requestedHeight;
        String state = f == null || !current ? "rendering" : f.stage().label() + (f.last() ? " done" : "");
        // ASCII separators: simple window managers' title fonts lack the dashes
        window.setTitle(String.format(Locale.ROOT, "rt | %s | %dx%d | full frame %s | step %.3g%s",
                state, requestedWidth, requestedHeight, lastFullMillis < 0 ? "-" : lastFullMillis + " ms",
                nav.step(), note));
    }

    /** Ctrl+S: writes what is shown as rt-view-N.png and prints the scene lines for this view. */
    void save() {
        Frame f = panel.frame();
        if (f == null) return;
        Path file = ViewExport.nextFreeFile(saveDir);
        Image image = ViewExport.resize(f.image(), f.width(), f.height());
        try {
            ViewExport.writePng(image, file);
        } catch (IOException e) {
            err.println("rt: cannot write " + file + ": " + e.getMessage());
            note = " | save failed";
            updateTitle();
            return;
        }
        err.println("rt: saved " + file.toAbsolutePath() + " (" + image.width() + "x" + image.height() + ", "
                + f.stage().label() + "); to render this view, append to the scene the lines on standard output");
        out.print("## view of " + file.getFileName() + "\n" + ViewExport.sceneLines(f.camera()));
        out.flush();
        note = " | saved " + file.getFileName();
        updateTitle();
    }
}
