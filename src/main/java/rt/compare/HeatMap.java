package rt.compare;

import rt.render.Image;

/**
 * A picture of where two images differ, the size of the expected one. A pixel where they are
 * equal shows the expected image in dim grey (a quarter of its brightness, so the scene can
 * still be recognised); a pixel that differs shows its largest channel difference d (1–255)
 * on a colour ramp that is logarithmic in d, so that the 1-level rounding differences that
 * renderers commonly show stand out as well as gross errors do:
 *
 * <pre>
 *   d    1     2      4      8       16     32      64   128      255
 *        blue  azure  green  yellow  amber  orange  red  magenta  white
 * </pre>
 *
 * Every ramp colour has a channel of at least 190 and every background grey is at most 63,
 * so a difference is never mistaken for the background.
 */
public final class HeatMap {
    /** The ramp's colours at d = 2^k, k = 0..8 (the last at d = 255). */
    private static final int[] STOPS = {
        0x466eff, 0x00beff, 0x00dc78, 0xc8e600, 0xffc800, 0xff6e00, 0xff0000, 0xff00aa, 0xffffff};
    /** Levels the legend shows, one per stop. */
    public static final int[] LEGEND = {1, 2, 4, 8, 16, 32, 64, 128, 255};

    private HeatMap() {}

    /** The heat map of {@code actual} against {@code expected} (same size). */
    public static Image of(Image expected, Image actual) {
        int[] e = expected.rgb(), a = actual.rgb(), out = new int[e.length];
        for (int i = 0; i < e.length; i++) {
            int d = Difference.pixel(e[i], a[i]);
            out[i] = d == 0 ? background(e[i]) : colour(d);
        }
        return new Image(expected.width(), expected.height(), out);
    }

    /** An equal pixel: the expected colour's luma (Rec. 601 weights) at a quarter, as grey. */
    public static int background(int rgb) {
        int luma = (299 * (rgb >>> 16 & 255) + 587 * (rgb >>> 8 & 255) + 114 * (rgb & 255)) / 1000;
        int g = luma / 4;
        return g << 16 | g << 8 | g;
    }

    /** The ramp colour for a difference of {@code d} levels, 1 ≤ d ≤ 255. */
    public static int colour(int d) {
        if (d <= 1) return STOPS[0];
        double k = Math.log(Math.min(d, 255)) / Math.log(2);     // 0 .. 7.99
        double top = Math.log(255) / Math.log(2);
        int i = (int) k;
        if (i >= 7) return mix(STOPS[7], STOPS[8], (k - 7) / (top - 7)); // 128 .. 255 onto the last segment
        return mix(STOPS[i], STOPS[i + 1], k - i);
    }

    private static int mix(int p, int q, double t) {
        int out = 0;
        for (int shift = 16; shift >= 0; shift -= 8) {
            int a = p >>> shift & 255, b = q >>> shift & 255;
            out |= (int) Math.round(a + (b - a) * t) << shift;
        }
        return out;
    }

    /** {@code #rrggbb}, for the report's legend. */
    public static String css(int rgb) { return String.format("#%06x", rgb & 0xffffff); }
}
