package rt.tools;

import java.io.IOException;
import java.io.Writer;

/**
 * Builds RTS text fast: numbers in fixed point with at most six decimals (no exponent, no
 * locale), lines appended to one buffer that is flushed to the writer in large pieces.
 */
final class SceneText {
    private final Writer out;
    private final StringBuilder b = new StringBuilder(1 << 16);

    SceneText(Writer out) { this.out = out; }

    SceneText word(String w) throws IOException {
        if (b.length() > 0 && b.charAt(b.length() - 1) != '\n') b.append(' ');
        b.append(w);
        return this;
    }

    SceneText num(double v) throws IOException {
        if (b.length() > 0 && b.charAt(b.length() - 1) != '\n') b.append(' ');
        appendFixed(b, v);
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
    static void appendFixed(StringBuilder b, double v) {
        if (!Double.isFinite(v)) throw new IllegalArgumentException("not a finite number: " + v);
        long micro = Math.round(v * 1e6);
        if (micro < 0) {
            b.append('-');
            micro = -micro;
        }
        b.append(micro / 1_000_000);
        long frac = micro % 1_000_000;
        if (frac != 0) {
            b.append('.');
            int digits = 6;
            while (frac % 10 == 0) {
                frac /= 10;
                digits--;
            }
            String f = Long.toString(frac);
            for (int i = f.length(); i < digits; i++) b.append('0');
            b.append(f);
        }
    }
}
