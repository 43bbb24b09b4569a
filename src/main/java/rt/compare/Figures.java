package rt.compare;

import java.util.Locale;

/** How compare writes its numbers, the same on the terminal and in the report (never in a locale's format). */
final class Figures {
    private Figures() {}

    /** A percentage with up to 4 decimals and no trailing zeros: {@code 0}, {@code 0.1}, {@code 0.0004}. */
    static String percent(double p) {
        String s = String.format(Locale.ROOT, "%.4f", p);
        if (s.indexOf('.') >= 0) s = s.replaceAll("0+$", "").replaceAll("\\.$", "");
        return s.equals("0") && p > 0 ? "<0.0001" : s;
    }

    /** PSNR in dB with 2 decimals, or {@code inf} for equal images. */
    static String psnr(double db) {
        return Double.isInfinite(db) ? "inf" : String.format(Locale.ROOT, "%.2f", db);
    }
}
