package rt.window;

import java.io.IOException;
import java.io.PrintStream;
import java.util.Optional;
import javax.swing.SwingUtilities;
import rt.render.RenderOptions;
import rt.watch.FileWatcher;
import rt.watch.Snapshot;

/**
 * Follows the window's FILEs: reads each new state its {@link FileWatcher} reports, decides
 * whether it is shown ({@link Reading#reasonNotShown}), compiles the ones that are (the
 * acceleration structure included) on the watcher's thread, never the event thread, and hands
 * the outcome to the window. Standard error gets every reading's messages, as on the first.
 */
final class SceneFollower implements FileWatcher.Listener, AutoCloseable {
    private final ViewWindow window;
    private final RenderOptions options;
    private final boolean strict;
    private final PrintStream err;
    private final FileWatcher watcher;
    // the watcher's thread only (it reports one state at a time)
    private Snapshot.Digest lastRead;
    private SceneVersion accepted;

    private SceneFollower(ViewWindow window, Snapshot first, SceneVersion shown, RenderOptions options, boolean strict,
            PrintStream err) {
        this.window = window;
        this.options = options;
        this.strict = strict;
        this.err = err;
        this.lastRead = first.digest();
        this.accepted = shown;
        this.watcher = FileWatcher.start(first, this);
    }

    /**
     * Starts following the files {@code first} was read from; {@code shown} is what the window
     * shows now. {@code strict}: see {@link Reading#reasonNotShown}.
     */
    static SceneFollower start(ViewWindow window, Snapshot first, SceneVersion shown, RenderOptions options, boolean strict,
            PrintStream err) {
        return new SceneFollower(window, first, shown, options, strict, err);
    }

    @Override
    public void changed(Snapshot snapshot) {
        err.println("rt: " + String.join(", ", snapshot.digest().changedSince(lastRead)) + " changed: reading the scene again");
        lastRead = snapshot.digest();
        try {
            consider(Reading.of(snapshot));
        } catch (OutOfMemoryError e) { // reading or compiling a scene too big for the heap
            consider(Reading.failed(String.join(", ", snapshot.names()), "out of memory reading it (run java -Xmx...)"));
        }
    }

    @Override
    public void unreadable(IOException problem) {
        lastRead = null;
        consider(Reading.unreadable(problem));
    }

    /** Shows {@code r} in the window, or keeps the picture there and shows why not. */
    private void consider(Reading r) {
        for (Message m : r.messages()) err.println(m.text());
        Optional<String> reason = r.reasonNotShown(accepted.reading(), strict);
        if (reason.isPresent()) {
            holdBack(r, reason.get());
            return;
        }
        SceneVersion v = SceneVersion.compile(accepted.number() + 1, r, options);
        boolean cameraChanged = !v.camera().equals(accepted.camera());
        accepted = v;
        SwingUtilities.invokeLater(() -> window.showScene(v, cameraChanged));
    }

    private void holdBack(Reading r, String reason) {
        err.println("rt: this save is not shown: " + reason + "; the window keeps the last good picture");
        Reading kept = r.withoutScene();
        SwingUtilities.invokeLater(() -> window.holdBack(kept, reason));
    }

    @Override
    public void close() { watcher.close(); }
}
