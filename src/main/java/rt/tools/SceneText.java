package rt.tools;

import java.io.IOException;
import java.io.Writer;

/**
 * Builds RTS text fast: numbers in fixed point with at most six decimals, or another fixed
 * number (no exponent, no locale), lines appended to one buffer that is flushed to the
 * writer in large pieces.
 */
final class SceneText {
    /** The largest magnitude of the seed's number format: 1–4 digits, '.', 1–4 digits (RTS-SPEC §1). */
    static final double SEED_MAX = 9999.9999;
    static final int SEED_DECIMALS = 4;

    private final Writer out;
    private final StringBuilder b = new StringBuilder(1 << 16);
    private final int decimals;
    private final boolean seedFormat;
    private long beyondSeed;

    SceneText(Writer out) { this(out, 6, false); }

    /**
     * Numbers with at most {@code decimals} decimals; with {@code seedFormat}, a number beyond
     * the seed's format (more than 4 decimals, or |v| &gt; 9999.9999) is a bug of the caller and throws.
     */
    SceneText(Writer out, int decimals, boolean seedFormat) {
        if (seedFormat && decimals > SEED_DECIMALS) throw new IllegalArgumentException("the seed format has 4 decimals");
        this.out = out;
        this.decimals = decimals;
        this.seedFormat = seedFormat;
    }

    int decimals() { return decimals; }

    /** Numbers written so far that do not fit the seed's format (more than 4 decimals, or beyond 9999.9999). */
    long beyondSeedFormat() { return beyondSeed; }

    SceneText word(String w) throws IOException {
        if (b.length() > 0 && b.charAt(b.length() - 1) != '\n') b.append(' ');
        b.append(w);
        return this;
    }

    SceneText num(double v) throws IOException {
        double written = round(v, decimals);
        if (!(Math.abs(written) <= SEED_MAX) || (decimals > SEED_DECIMALS && written != round(v, SEED_DECIMALS))) {
            if (seedFormat) throw new IllegalStateException(v + " does not fit the seed's number format");
            beyondSeed++;
        }
        if (b.length() > 0 && b.charAt(b.length() - 1) != '\n') b.append(' ');
        appendFixed(b, v, decimals);
        return this;
    }

    SceneText num(long v) throws IOException {
        if (b.length() > 0 && b.charAt(b.length() - 1) != '\n') b.append(' ');
        b.append(v);
        return this;
    }

    void end() throws IOException {
        b.append('\n');
        if (b.length() > (1 << 16) - 256) flush();
    }

    void line(String text) throws IOException {
        b.append(text);
        end();
    }

    void flush() throws IOException {
        out.append(b);
        b.setLength(0);
        out.flush();
    }

    /** v rounded to 6 decimals, trailing zeros dropped: -0.5 → "-0.5", 2 → "2". */
    static void appendFixed(StringBuilder b, double v) { appendFixed(b, v, 6); }

    private static final double[] POWERS = {1, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15};
    private static final long[] LONG_POWERS = {1, 10, 100, 1_000, 10_000, 100_000, 1_000_000, 10_000_000, 100_000_000,
        1_000_000_000, 10_000_000_000L, 100_000_000_000L, 1_000_000_000_000L, 10_000_000_000_000L,
        100_000_000_000_000L, 1_000_000_000_000_000L};
    /** 2^53: below it, v·10^d rounds to an exact long and back. */
    private static final double EXACT = 9007199254740992.0;

    /**
     * v as it reads back once written with {@code decimals} decimals: the scene reader parses
     * "m/10^d" to the correctly rounded double of that fraction, and so does m / 10^d here, so
     * code that checks the written geometry (zero-area triangles) sees the reader's numbers.
     */
    static double round(double v, int decimals) {
        double scaled = v * POWERS[decimals];
        return Math.abs(scaled) < EXACT ? Math.round(scaled) / POWERS[decimals] : v;
    }

    /** v rounded to {@code decimals} (0–15) decimals, trailing zeros dropped: -0.5 → "-0.5", 2 → "2". */
    static void appendFixed(StringBuilder b, double v, int decimals) {
        if (!Double.isFinite(v)) throw new IllegalArgumentException("not a finite number: " + v);
        double scaled = v * POWERS[decimals];
        if (!(Math.abs(scaled) < EXACT)) {
            // beyond 2^53 the double has no digits left at this many decimals: print it exactly
            b.append(new java.math.BigDecimal(v).setScale(decimals, java.math.RoundingMode.HALF_EVEN)
                    .stripTrailingZeros().toPlainString());
            return;
        }
        long m = Math.round(scaled);
        if (m < 0) {
            b.append('-');
            m = -m;
        }
        long unit = LONG_POWERS[decimals];
        b.append(m / unit);
        long frac = m % unit;
        if (frac != 0) {
            b.append('.');
            int digits = decimals;
            while (frac % 10 == 0) {
                frac /= 10;
                digits--;
            }
            for (long d = frac * 10; d < LONG_POWERS[digits]; d *= 10) b.append('0'); // leading zeros of the fraction
            b.append(frac);
        }
    }
}
