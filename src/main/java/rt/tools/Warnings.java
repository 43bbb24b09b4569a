package rt.tools;

import java.io.PrintStream;
import java.util.LinkedHashMap;
import java.util.Map;

/**
 * The converter's messages on standard error: {@code FILE:LINE: warning: text}, like the
 * scene reader's. A file with thousands of lines of one unsupported kind gets the first
 * {@link #PER_KIND} of them and then one line with the count of the rest, so the messages
 * stay readable and none is silently lost.
 */
final class Warnings {
    static final int PER_KIND = 3;
    private final PrintStream err;
    /** The head of a note: the command, {@code rt stage} say. */
    private final String name;

    /** How many warnings of one kind one file had. */
    private static final class Tally {
        final String file, kind;
        int n;

        Tally(String file, String kind) {
            this.file = file;
            this.kind = kind;
        }
    }

    private final Map<String, Tally> tallies = new LinkedHashMap<>();

    Warnings(PrintStream err) { this(err, "generate"); }

    Warnings(PrintStream err, String name) {
        this.err = err;
        this.name = name;
    }

    /** A problem at one line of a file; {@code kind} groups the messages that are counted together. */
    void warn(String file, int line, String kind, String text) {
        Tally t = tallies.computeIfAbsent(file + '\u0000' + kind, k -> new Tally(file, kind));
        if (++t.n <= PER_KIND) err.println(file + ":" + line + ": warning: " + text);
    }

    /** A message about the whole conversion. */
    void note(String text) { err.println(name + ": " + text); }

    /** Prints, for each kind that had more than {@link #PER_KIND} messages, how many were not shown. */
    void finish() {
        for (Tally t : tallies.values()) {
            if (t.n > PER_KIND) err.println(t.file + ": " + (t.n - PER_KIND) + " more '" + t.kind + "' warnings not shown");
        }
        tallies.clear();
    }
}
