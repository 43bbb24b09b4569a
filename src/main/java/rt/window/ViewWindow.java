package rt.window;

import java.awt.event.ComponentAdapter;
import java.awt.event.ComponentEvent;
import java.awt.event.MouseAdapter;
import java.awt.event.MouseEvent;
import java.awt.event.WindowAdapter;
import java.awt.event.WindowEvent;
import java.io.IOException;
import java.io.PrintStream;
import java.lang.reflect.InvocationTargetException;
import java.nio.file.Path;
import java.util.Locale;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.atomic.AtomicLong;
import javax.swing.JFrame;
import javax.swing.SwingUtilities;
import javax.swing.WindowConstants;
import rt.explain.PixelExplanation;
import rt.parse.ReadResult;
import rt.render.Image;
import rt.render.RenderOptions;
import rt.scene.Scene;
import rt.watch.Snapshot;
import rt.window.ProgressiveRenderer.Frame;
import rt.window.ProgressiveRenderer.View;

/**
 * {@code rt --window}: a Swing window that shows the scene from a camera the keys move,
 * rendered progressively by a {@link ProgressiveRenderer}, and, when the scene came from
 * FILEs, follows them ({@link SceneFollower}): each save is rendered from the view the user
 * is at, unless its camera line changed. The scene's messages are listed below the picture.
 * A click on the picture explains that pixel in a panel beside it ({@link ExplainPanel}),
 * as {@code rt --explain X,Y} would for this view; the panel follows the view and the scene
 * (a move or a save explains the same place again). All state but the latch and the
 * explaining thread's generation lives on the event dispatch thread. With
 * {@code -Drt.window.timings=true} every shown frame's latency (request to painted) goes to
 * standard error.
 */
public final class ViewWindow {
    private final JFrame window;
    private final ViewPanel panel;
    private final MessagesPanel messages = new MessagesPanel();
    private final WindowLayout layout;
    private final Navigation nav;
    private final ProgressiveRenderer progressive;
    private final Path saveDir;
    private final PrintStream out, err;
    private final boolean logTimings = Boolean.getBoolean("rt.window.timings");
    private final CountDownLatch closed = new CountDownLatch(1);
    private SceneFollower follower; // null: nothing to follow (standard input, or a scene given directly)
    private SceneVersion version;   // what is rendered
    private Reading listed;         // whose messages are listed: the version's, or a newer save's not shown
    private String notShown;        // why the newest save is not on screen; null when it is
    private View requested;
    private long lastFullMillis = -1;
    private String note = "";
    private final ExplainPanel explainPanel = new ExplainPanel(this::closeExplanation);
    /** The clicked point of the view, or x = −1: nothing to explain. */
    private int pickX = -1, pickY;
    /** The latest explanation asked for: older ones still running are dropped. */
    private final AtomicLong explainGeneration = new AtomicLong();
    private ExecutorService explaining; // one thread (an Explainer is not thread-safe), made at the first click
    private String explained = "";      // the explanation's headline, for the title

    private ViewWindow(SceneVersion first, RenderOptions o, Path saveDir, PrintStream out, PrintStream err) {
        this.saveDir = saveDir;
        this.out = out;
        this.err = err;
        version = first;
        nav = new Navigation(first.camera(), first.step());
        panel = new ViewPanel(o.width(), o.height());
        progressive = new ProgressiveRenderer(ProgressiveRenderer.defaultStages(o.samples()), this::deliver);
        panel.addShownListener(this::shown);
        window = new JFrame("rt");
        window.setDefaultCloseOperation(WindowConstants.DISPOSE_ON_CLOSE);
        layout = new WindowLayout(window, panel);
        KeyBindings.install(panel, this);
        panel.addMouseListener(new MouseAdapter() {
            @Override
            public void mousePressed(MouseEvent e) {
                if (javax.swing.SwingUtilities.isLeftMouseButton(e)) pick(e.getX(), e.getY());
            }
        });
        panel.addComponentListener(new ComponentAdapter() {
            @Override
            public void componentResized(ComponentEvent e) { requestRender(); }
        });
        window.addWindowListener(new WindowAdapter() {
            @Override
            public void windowClosed(WindowEvent e) {
                progressive.close();
                if (follower != null) follower.close();
                if (explaining != null) explaining.shutdownNow();
                closed.countDown();
            }
        });
        window.pack();
        list(first.reading());
        window.setLocationRelativeTo(null);
        window.setVisible(true);
        panel.requestFocusInWindow();
        requestRender();
    }

    /**
     * {@code rt --window}: opens the window on the input {@code first} was read from, following
     * its files if it has any, with internal errors on any thread reported in one line. Throws
     * {@link java.awt.HeadlessException} without a display. Not from the event thread.
     *
     * @param strict {@code --strict}: a save with any message is not shown, not only one with new errors
     */
    public static ViewWindow show(Snapshot input, ReadResult first, RenderOptions options, boolean strict, Path saveDir,
            PrintStream out, PrintStream err) {
        // a bug in a render thread or a key action: one line, no stack trace (RT_DEBUG=1 shows it)
        Thread.setDefaultUncaughtExceptionHandler((t, e) -> {
            err.println("rt: internal error in the window (" + t.getName() + "): " + e + " (please report it, with the scene)");
            if (System.getenv("RT_DEBUG") != null) e.printStackTrace(err);
        });
        return open(input, first, options, strict, saveDir, out, err);
    }

    /** Returns once the user has closed the window. */
    public void awaitClosed() throws InterruptedException { closed.await(); }

    /** Opens the window on a scene given directly (nothing to follow); call from any thread but the event thread. */
    static ViewWindow open(Scene scene, RenderOptions options, Path saveDir, PrintStream out, PrintStream err) {
        return open(SceneVersion.compile(1, Reading.of(scene), options), options, saveDir, out, err);
    }

    /** Opens the window on {@code input}, following its files if it has any; not from the event thread. */
    static ViewWindow open(Snapshot input, ReadResult first, RenderOptions options, boolean strict, Path saveDir, PrintStream out,
            PrintStream err) {
        SceneVersion v = SceneVersion.compile(1, Reading.of(input, first), options); // compiled once, re-used for every view
        ViewWindow w = open(v, options, saveDir, out, err);
        if (!input.files().isEmpty()) {
            SceneFollower f = SceneFollower.start(w, input, v, options, strict, err);
            onEventThread(() -> {
                if (w.isClosed()) f.close();
                else w.follower = f;
            });
        }
        return w;
    }

    private static ViewWindow open(SceneVersion v, RenderOptions options, Path saveDir, PrintStream out, PrintStream err) {
        ViewWindow[] made = new ViewWindow[1];
        onEventThread(() -> made[0] = new ViewWindow(v, options, saveDir, out, err));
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
    MessagesPanel messages() { return messages; }
    WindowLayout layout() { return layout; }
    SceneVersion sceneVersion() { return version; }
    ExplainPanel explainPanel() { return explainPanel; }

    /** Whether {@code f} is of the latest request and of the scene version rendered now (tests check what is painted). */
    boolean isLatest(Frame f) { return progressive.isCurrent(f) && f.scene() == version.number(); }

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

    /**
     * A save to show (from the {@link SceneFollower}): renders it from the view the user is
     * at, or from its own camera when the camera line changed, abandoning the frame in progress.
     */
    void showScene(SceneVersion v, boolean cameraChanged) {
        if (isClosed()) return;
        version = v;
        if (cameraChanged) nav.restart(v.camera(), v.step());
        notShown = null;
        list(v.reading());
        requestRender();
    }

    /** A save not to show: the picture stays, its messages and the reason are listed. */
    void holdBack(Reading r, String reason) {
        if (isClosed()) return;
        notShown = reason;
        list(r);
    }

    private void list(Reading r) {
        listed = r;
        if (!r.messages().isEmpty()) messages.show(r, notShown);
        layout.setBelow(r.messages().isEmpty() ? null : messages);
        updateTitle();
    }

    void close() { window.dispose(); }

    boolean isClosed() { return closed.getCount() == 0; }

    private void requestRender() {
        int w = panel.getWidth(), h = panel.getHeight();
        if (w < 1 || h < 1) return;
        View v = new View(version.renderer(), version.number(), nav.camera(), w, h);
        if (v.equals(requested)) return;
        requested = v;
        progressive.request(v);
        explainPicked();
        updateTitle();
    }

    /** A click at (x, y) of the view: explain that pixel. */
    void pick(int x, int y) {
        if (x < 0 || y < 0 || x >= panel.getWidth() || y >= panel.getHeight()) return;
        pickX = x;
        pickY = y;
        explainPicked();
    }

    /**
     * Explains the picked pixel of the view requested now, on the explaining thread, and shows
     * it beside the view unless a newer view, scene or click has come meanwhile. The pixel
     * is explained as the PNG of this view renders it: the options' samples, not the preview's.
     */
    private void explainPicked() {
        if (pickX < 0 || requested == null) return;
        View v = requested;
        SceneVersion sv = version;
        int x = Math.min(pickX, v.width() - 1), y = Math.min(pickY, v.height() - 1);
        long gen = explainGeneration.incrementAndGet();
        panel.mark(x, y);
        explainPanel.working(x, y);
        layout.setBeside(explainPanel);
        if (explaining == null) {
            explaining = Executors.newSingleThreadExecutor(r -> {
                Thread t = new Thread(r, "rt-explain");
                t.setDaemon(true);
                return t;
            });
        }
        explaining.execute(() -> {
            if (explainGeneration.get() != gen) return; // a newer one is queued
            PixelExplanation e;
            try {
                e = sv.explainer().explain(v.camera(), v.width(), v.height(), sv.renderer().options().samples(), x, y);
            } catch (RuntimeException | OutOfMemoryError failed) {
                SwingUtilities.invokeLater(() -> {
                    if (explainGeneration.get() == gen) explainPanel.failed(x, y, "cannot explain it: " + failed);
                });
                return;
            }
            SwingUtilities.invokeLater(() -> {
                if (explainGeneration.get() != gen || isClosed()) return;
                explainPanel.show(e);
                explained = ExplainPanel.headline(e);
                updateTitle();
            });
        });
    }

    private void closeExplanation() {
        pickX = -1;
        explainGeneration.incrementAndGet();
        explained = "";
        panel.mark(-1, -1);
        layout.setBeside(null);
        updateTitle();
        panel.requestFocusInWindow();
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
        boolean current = f != null && f.view().equals(requested);
        String state = f == null || !current ? "rendering" : f.stage().label() + (f.last() ? " done" : "");
        // the messages' count first, where a narrow title bar still shows it
        String problems = listed == null || listed.counts().isEmpty() ? "" : listed.counts() + " | ";
        if (notShown != null) problems = "save not shown: " + problems;
        int w = requested == null ? panel.getWidth() : requested.width(), h = requested == null ? panel.getHeight() : requested.height();
        // ASCII separators: simple window managers' title fonts lack the dashes
        window.setTitle(String.format(Locale.ROOT, "rt | %s%s | %dx%d | full frame %s | step %.3g%s%s",
                problems, state, w, h, lastFullMillis < 0 ? "-" : lastFullMillis + " ms", nav.step(),
                explained.isEmpty() ? "" : " | " + explained, note));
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
