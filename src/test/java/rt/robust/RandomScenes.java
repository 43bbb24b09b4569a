package rt.robust;

import java.nio.charset.StandardCharsets;
import java.util.Locale;
import java.util.SplittableRandom;

/**
 * Fast hostile-input generator for the bulk of the fuzzing: the same distributions as
 * {@link SceneFuzz} (line types with right and wrong field counts, numbers at and beyond every
 * limit, garbage, CRLF, tabs, nesting models and cycles, binary mutations, very long lines),
 * drawn from one seed so a failing case is reproduced by its seed alone.
 */
final class RandomScenes {
    private RandomScenes() {}

    static final String[] SPECIAL_NUMBERS = {"9999.9999", "-9999.9999", "0.0001", "-0.0001", "0", "-0", "1", "1e-300",
        "1e308", "-1e308", "1.7976931348623157e308", "2e308", "4.9e-324", "1e-400", "NaN", "Infinity", "-Infinity", "0x1p3",
        "1.5e", "--1", "+.5", "5.", ".5", "1e+", "1e99999", "1E-99999", "000000000000000000000001",
        "123456789012345678901234567890", "0.0000000000000000000000000001", "1_0", "1,5", "\u0661", "1d", "1f", "0.1.2",
        "+", "-", "e5"};
    static final String[] SPECIAL_INDICES = {"-1", "+3", "3.0", "2147483647", "2147483648", "9223372036854775807",
        "99999999999999999999999", "x", "1e2"};
    static final String[] FLAGS = {"d", "s", "a", "x", "X", "h", "dd", "?", "9bad", "a.b", "\u00e9"};
    static final String[] ODD_TYPES = {"##", "## comment ## vv 1 2 3", "#", "zz", "VV", "v", "vvv", "\u0000\u0001", "ss1", "\u00ff\u00fe"};
    static final String[] SEPARATORS = {" ", " ", " ", "\t", "  ", " \t "};

    /** A generated scene, then (for {@code mutate}) one to six byte-level mutations. */
    static byte[] scene(long seed, boolean mutate) {
        SplittableRandom r = new SplittableRandom(seed);
        StringBuilder sb = new StringBuilder();
        int lines = r.nextInt(81);
        boolean finalEnd = r.nextBoolean();
        for (int i = 0; i < lines; i++) {
            line(r, sb);
            if (i < lines - 1 || finalEnd) {
                int e = r.nextInt(17);
                sb.append(e < 12 ? "\n" : e < 15 ? "\r\n" : e < 16 ? "\r" : "\n\n");
            }
        }
        byte[] b = sb.toString().getBytes(StandardCharsets.ISO_8859_1);
        if (mutate) {
            for (int k = 1 + r.nextInt(6); k > 0; k--) {
                byte[] bytes = new byte[r.nextInt(17)];
                for (int i = 0; i < bytes.length; i++) bytes[i] = (byte) r.nextInt(256);
                b = new SceneFuzz.Mutation(r.nextInt(7), r.nextDouble(), r.nextDouble(), bytes).apply(b);
            }
        }
        return b;
    }

    /** Raw bytes, with line ends and the letters of line types over-represented. */
    static byte[] raw(long seed) {
        SplittableRandom r = new SplittableRandom(seed);
        byte[] b = new byte[r.nextInt(601)];
        String common = "vsatcdphxuiorem0123456789.-e#";
        for (int i = 0; i < b.length; i++) {
            int k = r.nextInt(10);
            b[i] = k < 6 ? (byte) r.nextInt(256) : k < 8 ? (byte) "\n\r \t".charAt(r.nextInt(4)) : (byte) common.charAt(r.nextInt(common.length()));
        }
        return b;
    }

    private static void line(SplittableRandom r, StringBuilder sb) {
        int k = r.nextInt(14);
        String type = k < 12 ? SceneFuzz.TYPES.get(r.nextInt(SceneFuzz.TYPES.size())) : k < 13 ? pick(r, ODD_TYPES) : junk(r, 4);
        int n = SceneFuzz.arity(type);
        int c = r.nextInt(12);
        int count = c < 8 ? n : c < 10 ? r.nextInt(Math.max(1, n)) : c < 11 ? n + 1 + r.nextInt(4) : 70;
        if (r.nextInt(8) == 0) sb.append(pick(r, SEPARATORS));
        sb.append(type);
        for (int i = 0; i < count; i++) sb.append(pick(r, SEPARATORS)).append(field(r, type));
        if (r.nextInt(8) == 0) sb.append('\t');
    }

    private static String field(SplittableRandom r, String type) {
        boolean odd = r.nextInt(7) == 0;
        switch (type) {
            case "ts", "ss", "ps", "cc", "rv" -> { if (!odd) return index(r); }
            case "so", "io" -> { if (!odd) return pick(r, SceneFuzz.NAMES.toArray(String[]::new)); }
            case "eo" -> { if (!odd) return r.nextBoolean() ? "h" : "x"; }
            case "se" -> { if (!odd) return pick(r, new String[] {"d", "s", "a", "x", "2", "1000000000"}); }
            default -> { if (!odd) return number(r); }
        }
        int k = r.nextInt(14);
        return k < 6 ? number(r) : k < 9 ? index(r) : k < 11 ? pick(r, SceneFuzz.NAMES.toArray(String[]::new))
                : k < 13 ? pick(r, FLAGS) : junk(r, 12);
    }

    private static String number(SplittableRandom r) {
        int k = r.nextInt(18);
        if (k < 6) return Integer.toString(r.nextInt(-3, 31));
        if (k < 12) return String.format(Locale.ROOT, "%.4f", r.nextDouble(-10000, 10000));
        if (k < 14) return Double.toString(Double.longBitsToDouble(r.nextLong())); // any double, NaN and ∞ included
        if (k < 17) return pick(r, SPECIAL_NUMBERS);
        return junk(r, 8);
    }

    private static String index(SplittableRandom r) {
        return r.nextInt(9) < 8 ? Integer.toString(r.nextInt(25)) : pick(r, SPECIAL_INDICES);
    }

    private static String junk(SplittableRandom r, int max) {
        StringBuilder sb = new StringBuilder();
        for (int i = r.nextInt(max + 1); i > 0; i--) sb.append((char) r.nextInt(256));
        return sb.toString();
    }

    private static String pick(SplittableRandom r, String[] a) { return a[r.nextInt(a.length)]; }

}
