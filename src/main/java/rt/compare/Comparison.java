package rt.compare;

import java.io.IOException;
import java.util.List;
import rt.compare.PairResult.Verdict;
import rt.render.Image;

/**
 * Compares pairs of images one at a time (only one pair's pixels are in memory at once) and
 * hands each heat map to the sinks that asked for one.
 */
public final class Comparison {
    private Comparison() {}

    /** What the whole run found; the command turns it into its exit status. */
    public enum Outcome { ALL_WITHIN, SOME_DIFFER, UNREADABLE }

    /**
     * Compares one pair: reads both images, measures them and gives the heat map to the sinks.
     *
     * @throws IOException when a sink cannot write (an unreadable input is a result, not an exception)
     */
    public static PairResult compare(Pair pair, Tolerance tolerance, List<HeatSink> sinks) throws IOException {
        if (pair.expected() == null) return PairResult.problem(pair, Verdict.MISMATCH, "missing on the expected side (no " + pair.name() + ".png)");
        if (pair.actual() == null) return PairResult.problem(pair, Verdict.MISMATCH, "missing on the actual side (no " + pair.name() + ".png)");
        Image expected, actual;
        try {
            expected = ImageFiles.read(pair.expected());
            actual = ImageFiles.read(pair.actual());
        } catch (IOException e) {
            return PairResult.problem(pair, Verdict.UNREADABLE, e.getMessage());
        }
        if (expected.width() != actual.width() || expected.height() != actual.height()) {
            return PairResult.problem(pair, Verdict.MISMATCH, "size " + actual.width() + "x" + actual.height() + ", expected "
                    + expected.width() + "x" + expected.height());
        }
        Difference d = Difference.of(expected, actual, tolerance.levels());
        if (!sinks.isEmpty()) {
            Image heat = HeatMap.of(expected, actual);
            for (HeatSink s : sinks) s.accept(pair, heat);
        }
        return PairResult.measured(pair, d, tolerance);
    }

    public static Outcome outcome(List<PairResult> results) {
        Outcome o = Outcome.ALL_WITHIN;
        for (PairResult r : results) {
            if (r.verdict() == Verdict.UNREADABLE) return Outcome.UNREADABLE;
            if (r.verdict().failed()) o = Outcome.SOME_DIFFER;
        }
        return o;
    }

    /** {@code 9 pairs: 8 ok, 1 FAIL (no pixel more than 1 level off); worst: NAME (figures)}. */
    public static String summary(List<PairResult> results, Tolerance tolerance) {
        long failed = results.stream().filter(r -> r.verdict().failed()).count();
        StringBuilder s = new StringBuilder();
        s.append(results.size()).append(results.size() == 1 ? " pair: " : " pairs: ").append(results.size() - failed)
                .append(" ok, ").append(failed).append(" FAIL (ok: ").append(tolerance.describe()).append(")");
        results.stream().min(PairResult.WORST_FIRST).ifPresent(w -> {
            if (w.difference() == null || w.difference().largest() > 0) {
                s.append("; worst: ").append(w.pair().name()).append(" (").append(w.figures()).append(")");
            }
        });
        return s.toString();
    }
}
