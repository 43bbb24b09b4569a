package rt.cli;

import java.io.PrintStream;
import java.util.IdentityHashMap;
import java.util.function.LongConsumer;
import rt.accel.BvhTree;
import rt.scene.Group;
import rt.scene.Instance;
import rt.scene.Scene;

/**
 * A long load's progress on a terminal, as {@link ProgressBar} shows a long render's: first
 * the input read (its bytes, against the files' sizes; from a pipe, the megabytes so far),
 * then the BVH build (boxes placed in leaves, against the scene's triangles), each shown
 * only once it has taken a second. Fed by the reader on the calling thread; the build, which
 * runs inside the renderer's set-up, is watched by a daemon thread.
 */
final class LoadProgress implements LongConsumer {
    private static final long POLL_MILLIS = 100;

    private final PrintStream err;
    private final long inputBytes;
    private final long start = System.nanoTime();
    private ProgressBar reading;
    private long shownMegabytes = -1;
    private Thread watcher;
    private volatile boolean building;
    private ProgressBar build;

    /** {@code inputBytes}: the input's size, or −1 when it is not known (a pipe). */
    LoadProgress(PrintStream err, long inputBytes) {
        this.err = err;
        this.inputBytes = inputBytes;
        if (inputBytes > 0) reading = new ProgressBar(err, 1000, "reading");
    }

    /** Bytes read so far (the reader calls this). */
    @Override
    public void accept(long bytes) {
        if (reading != null) {
            reading.accept((int) Math.min(1000, 1000 * bytes / inputBytes));
        } else if (System.nanoTime() - start >= ProgressBar.DELAY_NANOS && bytes >> 20 != shownMegabytes) {
            shownMegabytes = bytes >> 20;
            err.print("\rrt: reading " + shownMegabytes + " MB");
            err.flush();
        }
    }

    /** Reading is done; the BVHs of {@code scene}'s meshes are about to be built. */
    void building(Scene scene) {
        endReading();
        long triangles = Math.max(1, meshTriangles(scene));
        long base = BvhTree.boxesBuilt();
        build = new ProgressBar(err, 1000, "building the BVH");
        building = true;
        watcher = new Thread(new Runnable() {
            @Override public void run() {
                while (building) {
                    build.accept((int) Math.min(999, 1000 * (BvhTree.boxesBuilt() - base) / triangles));
                    try {
                        Thread.sleep(POLL_MILLIS);
                    } catch (InterruptedException e) {
                        return;
                    }
                }
            }
        }, "rt-load-progress");
        watcher.setDaemon(true);
        watcher.start();
    }

    /** Clears whatever was drawn. */
    void finish() {
        endReading();
        if (watcher != null) {
            building = false;
            watcher.interrupt();
            try {
                watcher.join();
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
            watcher = null;
            build.finish();
        }
    }

    private void endReading() {
        if (reading != null) {
            reading.finish();
            reading = null;
        } else if (shownMegabytes >= 0) {
            err.print("\r" + " ".repeat(40) + "\r");
            err.flush();
            shownMegabytes = -1;
        }
    }

    /** Triangles stored in the scene's models, each model once (what the mesh builds place). */
    static long meshTriangles(Scene scene) {
        IdentityHashMap<Group, Boolean> seen = new IdentityHashMap<>();
        return triangles(scene.root(), seen);
    }

    private static long triangles(Group g, IdentityHashMap<Group, Boolean> seen) {
        if (seen.put(g, Boolean.TRUE) != null) return 0;
        long n = g.triangleCount();
        for (Instance i : g.instances()) n += triangles(i.model(), seen);
        return n;
    }
}
