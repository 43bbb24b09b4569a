package rt.parse;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import rt.parse.Diagnostic.Severity;

/** Collects the reader's messages; they are reported in line order once reading is done. */
final class Diagnostics {
    private final List<Diagnostic> list = new ArrayList<>();

    void warning(int line, String text) { list.add(new Diagnostic(line, Severity.WARNING, text)); }

    void error(int line, String text) { list.add(new Diagnostic(line, Severity.ERROR, text)); }

    /** All messages, sorted by line (stable, so one line's messages keep their order). */
    List<Diagnostic> sorted() {
        List<Diagnostic> copy = new ArrayList<>(list);
        copy.sort(Comparator.comparingInt(Diagnostic::line));
        return List.copyOf(copy);
    }
}
