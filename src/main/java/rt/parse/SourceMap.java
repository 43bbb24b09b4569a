package rt.parse;

import java.util.Arrays;

/**
 * Where each line of the (possibly concatenated) input came from, so that a message can name
 * the line the way a user sees it: {@code FILE:LINE} in the file they have open, the way
 * compilers write it so that editors jump there, or {@code rts:LINE} for standard input.
 *
 * <p>Lines are numbered 1.. over the whole input, as the reader counts them; each part (a
 * file) covers a contiguous run of them, starting at {@link #firstLine}.
 */
public final class SourceMap {
    /** The name standard input goes by in messages (RTS-SPEC §1: {@code rts:LINE}). */
    public static final String STANDARD_INPUT_NAME = "rts";
    private static final SourceMap STANDARD_INPUT = new SourceMap(new String[] {STANDARD_INPUT_NAME}, new int[] {1}, 1);

    private final String[] names;
    private final int[] firstLines; // ascending: part k covers firstLines[k] .. firstLines[k + 1] − 1
    private final int count;

    SourceMap(String[] names, int[] firstLines, int count) {
        this.names = names;
        this.firstLines = firstLines;
        this.count = count;
    }

    /** All lines come from standard input. */
    public static SourceMap standardInput() { return STANDARD_INPUT; }

    /** The name of the part that holds {@code line} (a file as given on the command line, or {@code rts}). */
    public String name(int line) { return names[part(line)]; }

    /** {@code line} of the whole input as the line number within its own part. */
    public int localLine(int line) { return line - firstLines[part(line)] + 1; }

    /** {@code FILE:LINE}, or {@code rts:LINE} for standard input. */
    public String locate(int line) {
        int k = part(line);
        return names[k] + ":" + (line - firstLines[k] + 1);
    }

    /**
     * How a message about line {@code from} names line {@code target}: {@code line K} when both
     * are in the same part (K its line there), else {@code line K of FILE}.
     */
    public String refer(int target, int from) {
        int k = part(target);
        String local = "line " + (target - firstLines[k] + 1);
        return k == part(from) ? local : local + " of " + names[k];
    }

    /** True when the input is more than one part, or a named file. */
    public boolean isFiles() { return this != STANDARD_INPUT; }

    private int part(int line) {
        int k = Arrays.binarySearch(firstLines, 0, count, line);
        if (k < 0) k = -k - 2;     // the last part starting before line
        return Math.max(k, 0);     // line 0 or below (never produced by the reader): the first part
    }
}
