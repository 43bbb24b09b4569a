package rt.cli;

import java.io.PrintStream;
import java.util.function.IntConsumer;

/**
 * A one-line progress bar on standard error for renders that take more than about a
 * second (shorter ones would only flicker). Fed the count of finished tiles from the worker
 * threads; redraws only when the shown percentage changes.
 */
final class ProgressBar implements IntConsumer {
    static final long DELAY_NANOS = 1_000_000_000L;
    private static final int WIDTH = 30;

    private final PrintStream err;
    private final int total;
    private final String label;
    private final long start = System.nanoTime();
    private int shown = -1;

    ProgressBar(PrintStream err, int total) { this(err, total, "rendering"); }

    /** A bar that says {@code label} (what is in progress) before it. */
    ProgressBar(PrintStream err, int total, String label) {
        this.err = err;
        this.total = total;
        this.label = label;
    }

    @Override
    public synchronized void accept(int done) {
        if (System.nanoTime() - start < DELAY_NANOS) return;
        int percent = (int) (100L * done / total);
        if (percent == shown) return;
        shown = percent;
        err.print(line(label, percent));
        err.flush();
    }

    /** Clears the bar, if one was drawn. */
    synchronized void finish() {
        if (shown < 0) return;
        err.print("\r" + " ".repeat(WIDTH + 20 + label.length()) + "\r");
        err.flush();
    }

    static String line(int percent) { return line("rendering", percent); }

    static String line(String label, int percent) {
        int filled = percent * WIDTH / 100;
        return "\rrt: " + label + " [" + "#".repeat(filled) + " ".repeat(WIDTH - filled) + "] " + percent + "%";
    }
}
