package rt.render;

import java.util.Arrays;

/**
 * The arithmetic of one ray's mirror chain (RTS-SPEC §3, §5). A hit reflects at most one
 * mirror ray, so a primary ray's recursion is a chain of levels k = 0, 1, 2, … with
 *
 * <pre>
 * c_k = clamp01(L_k + K_k ⊙ c_{k+1})        L_k: ambient + lights at hit k,  K_k = k_s there
 * </pre>
 *
 * per channel, and c = 0 beyond the last hit. The tracer walks the chain forwards, adding
 * each level's L_k and K_k here; {@link #colour} then evaluates c_0 from the last level
 * back, the very operations (and rounding) of the recursive formula.
 *
 * <p>Whether the chain may stop: as a function of the unknown colour x ∈ [0, 1] of the rest
 * of the chain, the root's colour is per channel a clamped affine map
 * h(x) = clamp(A + B·x, lo, hi), and appending a level composes in O(1):
 * h ∘ (x ↦ clamp01(L + K·x)) = clamp(A + B·L + B·K·x, lo', hi') with lo' = clamp(A, lo, hi),
 * hi' = clamp(A + B, lo, hi) (B ≥ 0, so h is monotone). Every term being non-negative, the
 * exact colour lies in [h(0), h(1)], whatever the rest of the chain holds.
 */
final class MirrorChain {
    /**
     * Below this the bounds say nothing more: h(0), h(1) and c_0 are each computed with a
     * rounding error of at most a few 10⁻¹² even for {@link Renderer#MAX_MIRROR_DEPTH} levels
     * (about 2⁻⁵³ per operation, a few operations per level), so a colour known to within
     * 10⁻¹⁰ (2.6·10⁻⁸ of a level) is known as well as the arithmetic can know it.
     */
    static final double RESOLUTION = 1e-10;

    /** Per level: L (r, g, b), then K (r, g, b). */
    private double[] level = new double[6 * 8];
    private int levels;
    /** The root's map h, per channel A, B, lo, hi, composed up to {@link #composed} levels. */
    private double ar, ag, ab, br, bg, bb, lor, log, lob, hir, hig, hib;
    private int composed;

    /** Starts a new chain. */
    void clear() {
        levels = composed = 0;
        ar = ag = ab = 0;
        br = bg = bb = 1;
        lor = log = lob = 0;
        hir = hig = hib = 1;
    }

    /** Appends the next level: its local colour L (ambient + lights, unclamped) and its mirror coefficient K = k_s. */
    void add(double lr, double lg, double lb, double kr, double kg, double kb) {
        if (6 * levels == level.length) level = Arrays.copyOf(level, 2 * level.length);
        double[] v = level;
        int i = 6 * levels++;
        v[i] = lr;
        v[i + 1] = lg;
        v[i + 2] = lb;
        v[i + 3] = kr;
        v[i + 4] = kg;
        v[i + 5] = kb;
    }

    /** Whether the last level added reflects (K ≠ 0 in some channel), so that a mirror ray follows it. */
    boolean reflects() {
        int i = 6 * levels - 6;
        return level[i + 3] > 0 || level[i + 4] > 0 || level[i + 5] > 0;
    }

    /**
     * Whether the colour of the chain so far is settled: in every channel the exact colour,
     * whatever the rest of the chain adds, is within {@code tolerance} of the colour with the
     * rest black (h(1) − h(0) ≤ tolerance), or, with {@code byteRule}, rounds to the same
     * 8-bit level as it (see {@link #sameLevel}).
     */
    boolean settled(double tolerance, boolean byteRule) {
        final double[] v = level;
        for (; composed < levels; composed++) { // h ← h ∘ (x ↦ clamp01(L + K·x)), per channel
            int i = 6 * composed;
            double l = lor, h = hir;
            lor = clamp(ar, l, h);
            hir = clamp(ar + br, l, h);
            ar += br * v[i];
            br *= v[i + 3];
            l = log;
            h = hig;
            log = clamp(ag, l, h);
            hig = clamp(ag + bg, l, h);
            ag += bg * v[i + 1];
            bg *= v[i + 4];
            l = lob;
            h = hib;
            lob = clamp(ab, l, h);
            hib = clamp(ab + bb, l, h);
            ab += bb * v[i + 2];
            bb *= v[i + 5];
        }
        return settled(ar, br, lor, hir, tolerance, byteRule) && settled(ag, bg, log, hig, tolerance, byteRule)
                && settled(ab, bb, lob, hib, tolerance, byteRule);
    }

    private static boolean settled(double a, double b, double lo, double hi, double tolerance, boolean byteRule) {
        double h0 = clamp(a, lo, hi), h1 = clamp(a + b, lo, hi);
        return h1 - h0 <= tolerance || byteRule && sameLevel(h0, h1);
    }

    /**
     * h(1) − h(0) of channel c after the last {@link #settled} call: how much more than the
     * colour with the rest of the chain black the exact colour can be.
     */
    double spread(int c) {
        return c == 0 ? clamp(ar + br, lor, hir) - clamp(ar, lor, hir)
                : c == 1 ? clamp(ag + bg, log, hig) - clamp(ag, log, hig)
                : clamp(ab + bb, lob, hib) - clamp(ab, lob, hib);
    }

    /**
     * Whether every colour in [low, high] is known to have one 8-bit level: true when the
     * interval is within {@link #RESOLUTION} (the arithmetic can say no more) or when it
     * rounds to one level with that margin on either side.
     */
    static boolean sameLevel(double low, double high) {
        return high - low <= RESOLUTION || Image.level(low - RESOLUTION) == Image.level(high + RESOLUTION);
    }

    /**
     * c_0 with black beyond the last level, into out[0..2]: c_k = clamp01(L_k + K_k·c_{k+1})
     * from the last level back (the last level's L alone, as when it casts no mirror ray).
     * Returns how many levels had a colour that was NaN or infinite before clamping.
     */
    int colour(double[] out) {
        final double[] v = level;
        int nonFinite = 0;
        int i = 6 * (levels - 1);
        double r = 0, g = 0, b = 0;
        if (levels > 0) { // the last level: no mirror term
            if (!Double.isFinite(v[i] + v[i + 1] + v[i + 2])) nonFinite++;
            r = clamp01(v[i]);
            g = clamp01(v[i + 1]);
            b = clamp01(v[i + 2]);
        }
        for (i -= 6; i >= 0; i -= 6) {
            double cr = v[i] + v[i + 3] * r, cg = v[i + 1] + v[i + 4] * g, cb = v[i + 2] + v[i + 5] * b;
            if (!Double.isFinite(cr + cg + cb)) nonFinite++;
            r = clamp01(cr);
            g = clamp01(cg);
            b = clamp01(cb);
        }
        out[0] = r;
        out[1] = g;
        out[2] = b;
        return nonFinite;
    }

    /** The levels added since {@link #clear}. */
    int levels() { return levels; }

    /** Level k's mirror coefficient K_k in channel c. */
    double mirror(int k, int c) { return level[6 * k + 3 + c]; }

    /**
     * What {@link #colour} computes, level by level (for explaining a pixel): into
     * sums[3k..3k+2] level k's L_k + K_k ⊙ c_{k+1} before clamping, into colours[3k..3k+2]
     * its clamped c_k. The same operations in the same order, so colours[0..2] is
     * {@link #colour}'s result bit for bit (MirrorChainTest checks it).
     */
    void levelColours(double[] sums, double[] colours) {
        final double[] v = level;
        double r = 0, g = 0, b = 0;
        for (int k = levels - 1; k >= 0; k--) {
            int i = 6 * k;
            double cr, cg, cb;
            if (k == levels - 1) { // the last level: no mirror term
                cr = v[i];
                cg = v[i + 1];
                cb = v[i + 2];
            } else {
                cr = v[i] + v[i + 3] * r;
                cg = v[i + 1] + v[i + 4] * g;
                cb = v[i + 2] + v[i + 5] * b;
            }
            sums[3 * k] = cr;
            sums[3 * k + 1] = cg;
            sums[3 * k + 2] = cb;
            colours[3 * k] = r = clamp01(cr);
            colours[3 * k + 1] = g = clamp01(cg);
            colours[3 * k + 2] = b = clamp01(cb);
        }
    }

    private static double clamp(double v, double lo, double hi) { return v > hi ? hi : v > lo ? v : lo; }

    static double clamp01(double c) {
        return c > 1 ? 1 : c > 0 ? c : 0; // NaN → 0
    }
}
