package rt.parse;

import ch.randelshofer.fastdoubleparser.JavaDoubleParser;

/**
 * The numbers of RTS (and OBJ) text, parsed from bytes without a String: one implementation
 * for the line-by-line reader ({@link LineTokenizer}) and the chunk parser ({@link ChunkParser}),
 * so both accept and refuse exactly the same fields and give exactly the same doubles.
 *
 * <p>Accepted: an optional sign, digits with an optional '.' and fraction (at least one digit
 * in all), an optional exponent {@code e}/{@code E} with an optional sign and at least one
 * digit; the value must be finite. Refused (NaN): everything else, so hexadecimal,
 * {@code NaN}, {@code Infinity}, type suffixes such as {@code 1d} and values that overflow.
 *
 * <p>The value is {@link Double#parseDouble}'s, bit for bit: up to 15 significant digits
 * and 22 decimals without an exponent (every number of the seed's format and of rt's
 * generators), Clinger's fast path (1990): the digits and the power of ten are both exact
 * doubles, so one IEEE division rounds correctly. Anything else goes to FastDoubleParser
 * (Lemire 2021's algorithm, the same bits as {@code Double.parseDouble}), here only once the
 * field is known to be in the grammar above.
 */
public final class Decimal {
    private Decimal() {}

    static final double[] POWERS_OF_TEN = new double[23];

    static {
        double p = 1;
        for (int k = 0; k < POWERS_OF_TEN.length; k++, p *= 10) POWERS_OF_TEN[k] = p;
    }

    /** The number in b[start, end), or NaN when it is refused. */
    public static double parse(byte[] b, int start, int end) {
        int i = start;
        if (i == end) return Double.NaN;
        boolean negative = false;
        if (b[i] == '+' || b[i] == '-') {
            negative = b[i] == '-';
            i++;
        }
        long mantissa = 0;
        int digits = 0, significant = 0, fraction = 0;
        boolean seenDot = false, simple = true;
        for (; i < end; i++) {
            byte c = b[i];
            if (c >= '0' && c <= '9') {
                digits++;
                if (seenDot) fraction++;
                if (mantissa != 0 || c != '0') significant++;
                if (significant <= 15) mantissa = mantissa * 10 + (c - '0');
                else simple = false;
            } else if (c == '.' && !seenDot) {
                seenDot = true;
            } else {
                break;
            }
        }
        if (digits == 0) return Double.NaN;
        if (i < end) {
            // only an exponent may follow
            if (b[i] != 'e' && b[i] != 'E') return Double.NaN;
            i++;
            if (i < end && (b[i] == '+' || b[i] == '-')) i++;
            int expDigits = 0;
            for (; i < end; i++, expDigits++) if (b[i] < '0' || b[i] > '9') return Double.NaN;
            if (expDigits == 0) return Double.NaN;
            simple = false;
        }
        if (simple && fraction <= 22) {
            double v = mantissa / POWERS_OF_TEN[fraction];
            return negative ? -v : v;
        }
        return slow(b, start, end);
    }

    /** A field in the grammar that the fast path cannot take: many digits, or an exponent. */
    private static double slow(byte[] b, int start, int end) {
        double v = JavaDoubleParser.parseDouble(b, start, end - start);
        return Double.isFinite(v) ? v : Double.NaN;
    }

    /**
     * The non-negative integer in b[start, end) (optional '+', digits), or −1 when it is not
     * one. Values beyond {@link Long#MAX_VALUE} saturate there.
     */
    public static long nonNegativeInteger(byte[] b, int start, int end) {
        int i = start;
        if (i < end && b[i] == '+') i++;
        if (i == end) return -1;
        long v = 0;
        for (; i < end; i++) {
            byte c = b[i];
            if (c < '0' || c > '9') return -1;
            v = v > (Long.MAX_VALUE - 9) / 10 ? Long.MAX_VALUE : v * 10 + (c - '0');
        }
        return v;
    }
}
