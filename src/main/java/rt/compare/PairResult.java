package rt.compare;

import java.util.Comparator;
import java.util.Locale;

/**
 * What comparing one pair found: its verdict, the figures when both images could be read and
 * have the same size, or the problem that stopped the comparison.
 */
public record PairResult(Pair pair, Verdict verdict, Difference difference, String problem) {
    public enum Verdict {
        /** Within the tolerance. */
        OK,
        /** Differs by more than the tolerance. */
        FAIL,
        /** The two images have different sizes, or one is missing: a failure that has no figures. */
        MISMATCH,
        /** An image could not be read (not an image, or an I/O error). */
        UNREADABLE;

        public boolean failed() { return this != OK; }
    }

    static PairResult measured(Pair pair, Difference d, Tolerance t) {
        return new PairResult(pair, t.allows(d) ? Verdict.OK : Verdict.FAIL, d, null);
    }

    static PairResult problem(Pair pair, Verdict verdict, String problem) {
        return new PairResult(pair, verdict, null, problem);
    }

    /**
     * Worst first: unreadable and mismatched pairs, then failures, then the rest, each by the
     * share of pixels over the threshold, then the largest difference, then the PSNR (lower is
     * worse); ties by name.
     */
    public static final Comparator<PairResult> WORST_FIRST = Comparator
            .comparingInt((PairResult r) -> r.verdict() == Verdict.UNREADABLE ? 0 : r.verdict() == Verdict.MISMATCH ? 1
                    : r.verdict() == Verdict.FAIL ? 2 : 3)
            .thenComparingLong(r -> r.difference() == null ? 0 : -r.difference().over())
            .thenComparingInt(r -> r.difference() == null ? 0 : -r.difference().largest())
            .thenComparingDouble(r -> r.difference() == null ? 0 : r.difference().psnr())
            .thenComparing(r -> r.pair().name());

    /** The figures in words, as the report shows them. */
    public String figures() {
        if (difference == null) return problem;
        Difference d = difference;
        String where = d.largest() == 0 ? "" : String.format(Locale.ROOT, " at (%d, %d)", d.largestX(), d.largestY());
        return String.format(Locale.ROOT, "largest difference %d%s, %d px (%s %%) more than %d %s off, PSNR %s dB, %dx%d",
                d.largest(), where, d.over(), Figures.percent(d.percentOver()), d.threshold(), d.threshold() == 1 ? "level" : "levels",
                Figures.psnr(d.psnr()), d.width(), d.height());
    }

    /**
     * The line compare prints: {@code NAME  max D  >N: P px  Q %  psnr X dB  ok|FAIL}, or the
     * name, {@code FAIL} (or {@code error} for an unreadable image) and the problem.
     */
    public String line(int nameWidth) {
        String name = String.format(Locale.ROOT, "%-" + Math.max(1, nameWidth) + "s", pair.name());
        if (difference == null) return name + "  " + (verdict == Verdict.UNREADABLE ? "error" : "FAIL") + ": " + problem;
        Difference d = difference;
        return String.format(Locale.ROOT, "%s  max %3d  >%d: %7d px %8.4f %%  psnr %6s dB  %s", name, d.largest(),
                d.threshold(), d.over(), d.percentOver(), Figures.psnr(d.psnr()), verdict == Verdict.OK ? "ok" : "FAIL");
    }
}
