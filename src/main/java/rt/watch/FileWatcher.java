package rt.watch;

import static java.nio.file.StandardWatchEventKinds.ENTRY_CREATE;
import static java.nio.file.StandardWatchEventKinds.ENTRY_DELETE;
import static java.nio.file.StandardWatchEventKinds.ENTRY_MODIFY;
import static java.nio.file.StandardWatchEventKinds.OVERFLOW;

import java.io.IOException;
import java.nio.file.ClosedWatchServiceException;
import java.nio.file.FileSystems;
import java.nio.file.Path;
import java.nio.file.WatchEvent;
import java.nio.file.WatchKey;
import java.nio.file.WatchService;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.concurrent.TimeUnit;

/**
 * Follows a set of files and reports each new content, on its own thread, once the files have
 * been quiet for {@link #QUIET_MILLIS} ms: a save that arrives in several writes (truncate,
 * write, write), or several saves in quick succession, come as one report of the last state.
 *
 * <p>Two ways of noticing, because neither alone is enough: the JDK's {@link WatchService}
 * on each file's directory (immediate where the platform has file events, as Linux's inotify;
 * a directory, not the file, so that a save that replaces the file by renaming another over it
 * is seen), and a poll of every file's {@link Fingerprint} each {@link #POLL_MILLIS} ms, for
 * platforms whose watch service itself polls slowly (macOS), network file systems that send no
 * events, files reached through links, and lost events. What decides is the content: a report
 * comes only when the bytes differ from the last reported ones, so a {@code touch} or an
 * unchanged save reports nothing.
 */
public final class FileWatcher implements AutoCloseable {
    /** A save is taken as finished when no further change came for this long. */
    public static final long QUIET_MILLIS = 30;
    /** ... or after this long even if the files keep changing (a report of a file written non-stop). */
    public static final long MAX_SETTLE_MILLIS = 500;
    /** How often the files' fingerprints are compared when no event comes. */
    public static final long POLL_MILLIS = 200;

    /** Told about each new state of the files, on the watcher's thread, one report at a time. */
    public interface Listener {
        /** The files hold new content (at least one differs from the last report). */
        void changed(Snapshot snapshot);

        /** A file could not be read (removed, not readable); the next readable state is reported as changed. */
        void unreadable(IOException problem);
    }

    private final List<Path> files;
    private final Listener listener;
    private final WatchService service; // null: polling only
    private final Map<Path, Set<Path>> namesByDirectory = new HashMap<>();
    private final Thread thread;
    private volatile boolean closed;
    // the watcher's thread only
    private Snapshot.Digest reported; // the content last reported; null after a failure
    private List<Fingerprint> seen;   // the fingerprints when the files were last read

    private FileWatcher(Snapshot baseline, Listener listener, boolean useEvents) {
        this.files = baseline.files();
        this.listener = listener;
        for (Path f : files) {
            Path abs = f.toAbsolutePath().normalize();
            Path dir = abs.getParent();
            if (dir != null && abs.getFileName() != null) namesByDirectory.computeIfAbsent(dir, d -> new HashSet<>()).add(abs.getFileName());
        }
        this.service = useEvents ? register(namesByDirectory.keySet()) : null;
        Snapshot.Digest first = baseline.digest(); // not the snapshot: its bytes need not stay
        thread = new Thread(() -> run(first), "rt-watch");
        thread.setDaemon(true);
    }

    /**
     * Starts following the files {@code baseline} was read from; the first report is of the
     * first content that differs from it (including a save made while it was being taken).
     */
    public static FileWatcher start(Snapshot baseline, Listener listener) {
        return start(baseline, listener, true);
    }

    /** {@code useEvents = false}: fingerprint polling only, as where the platform has no file events (tests). */
    static FileWatcher start(Snapshot baseline, Listener listener, boolean useEvents) {
        if (baseline.files().isEmpty()) throw new IllegalArgumentException("no files to follow");
        FileWatcher w = new FileWatcher(baseline, listener, useEvents);
        w.thread.start();
        return w;
    }

    /** True while the platform's file events are used beside the poll. */
    boolean usesEvents() { return service != null; }

    @Override
    public void close() {
        closed = true;
        thread.interrupt();
        if (service != null) {
            try {
                service.close();
            } catch (IOException ignored) {
                // closing: nothing more to report
            }
        }
    }

    private static WatchService register(Set<Path> directories) {
        WatchService ws = null;
        try {
            ws = FileSystems.getDefault().newWatchService();
            int registered = 0;
            for (Path dir : directories) {
                try {
                    dir.register(ws, ENTRY_CREATE, ENTRY_MODIFY, ENTRY_DELETE);
                    registered++;
                } catch (IOException | UnsupportedOperationException e) {
                    // this directory is polled only
                }
            }
            if (registered > 0) return ws;
            ws.close();
        } catch (IOException | UnsupportedOperationException e) {
            // no watch service: polling only
        }
        return null;
    }

    private void run(Snapshot.Digest baseline) {
        reported = baseline;
        seen = baseline.fingerprints();
        try {
            while (!closed) {
                boolean hinted = awaitEvent(POLL_MILLIS);
                if (!hinted && fingerprints().equals(seen)) continue;
                settle();
                if (!closed) readAndReport();
            }
        } catch (InterruptedException | ClosedWatchServiceException e) {
            // closed
        }
    }

    /** Reads the files and reports them if their content is new (a method of its own: no frame keeps the bytes afterwards). */
    private void readAndReport() {
        Snapshot now;
        try {
            now = Snapshot.read(files);
        } catch (IOException e) {
            seen = fingerprints();
            reported = null; // whatever comes back is news
            report(() -> listener.unreadable(e));
            return;
        }
        seen = now.digest().fingerprints();
        if (now.digest().sameContent(reported)) return;
        reported = now.digest();
        report(() -> listener.changed(now));
    }

    /** Runs a report; a listener's failure is handed to the thread's handler and the watching goes on. */
    private void report(Runnable r) {
        try {
            r.run();
        } catch (RuntimeException | OutOfMemoryError e) {
            Thread t = Thread.currentThread();
            t.getUncaughtExceptionHandler().uncaughtException(t, e);
        }
    }

    /** Waits until neither an event nor a fingerprint change has come for {@link #QUIET_MILLIS} (or the cap). */
    private void settle() throws InterruptedException {
        long deadline = System.nanoTime() + TimeUnit.MILLISECONDS.toNanos(MAX_SETTLE_MILLIS);
        List<Fingerprint> before = fingerprints();
        while (System.nanoTime() < deadline && !closed) {
            boolean hinted = awaitEvent(QUIET_MILLIS);
            List<Fingerprint> after = fingerprints();
            if (!hinted && after.equals(before)) return;
            before = after;
        }
    }

    /**
     * Waits up to {@code millis} for a file event about one of the files (any event counts when
     * the platform says some were lost); true if one came. Without a watch service, just waits.
     */
    private boolean awaitEvent(long millis) throws InterruptedException {
        if (service == null) {
            Thread.sleep(millis);
            return false;
        }
        long deadline = System.nanoTime() + TimeUnit.MILLISECONDS.toNanos(millis);
        boolean hinted = false;
        for (long left; !hinted && (left = deadline - System.nanoTime()) > 0; ) {
            WatchKey key = service.poll(left, TimeUnit.NANOSECONDS);
            if (key == null) break;
            hinted = concernsUs(key);
        }
        // take whatever else is already queued, so that it does not wake the next wait
        for (WatchKey key; (key = service.poll()) != null; ) hinted |= concernsUs(key);
        return hinted;
    }

    private boolean concernsUs(WatchKey key) {
        Set<Path> names = namesByDirectory.getOrDefault((Path) key.watchable(), Set.of());
        boolean ours = false;
        for (WatchEvent<?> e : key.pollEvents()) {
            if (e.kind() == OVERFLOW || (e.context() instanceof Path p && names.contains(p))) ours = true;
        }
        key.reset(); // false when the directory went away: the poll still covers its files
        return ours;
    }

    private List<Fingerprint> fingerprints() {
        List<Fingerprint> out = new ArrayList<>(files.size());
        for (Path f : files) out.add(Fingerprint.of(f));
        return out;
    }
}
