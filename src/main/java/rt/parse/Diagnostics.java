package rt.parse;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import rt.parse.Diagnostic.Severity;

/** Collects the reader's messages; they are reported in line order once reading is done. */
final class Diagnostics {
    private final List<Diagnostic> list = new ArrayList<>();
    // a class, not Comparator.comparingInt(Diagnostic::line): no lambda bootstrap at start-up
    private static final Comparator<Diagnostic> BY_LINE = new Comparator<>() {
        @Override public int compare(Diagnostic a, Diagnostic b) { return Integer.compare(a.line(), b.line()); }
    };

    void warning(int line, String text) { list.add(new Diagnostic(line, Severity.WARNING, text)); }

    void error(int line, String text) { list.add(new Diagnostic(line, Severity.ERROR, text)); }

    /** An error whose text names another line, {@code line seeLine} (see {@link Diagnostic#seeLine()}). */
    void error(int line, String text, int seeLine) { list.add(new Diagnostic(line, Severity.ERROR, text, seeLine)); }

    /** All messages, sorted by line (stable, so one line's messages keep their order). */
    List<Diagnostic> sorted() {
        List<Diagnostic> copy = new ArrayList<>(list);
        if (copy.size() > 1) copy.sort(BY_LINE);
        return List.copyOf(copy);
    }
}
