package rt.robust;

import java.io.ByteArrayOutputStream;
import java.nio.charset.StandardCharsets;
import java.util.List;
import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.Combinators;
import net.jqwik.api.Tuple;

/**
 * Generators of hostile RTS input for {@link ReaderFuzzTest}: lines of every type with
 * right and wrong field counts, numbers at and beyond every limit, garbage tokens, CRLF,
 * tabs, models that nest and instance each other in cycles; then byte-level mutations
 * (deletions, binary insertions, duplications, truncation, very long lines).
 */
final class SceneFuzz {
    private SceneFuzz() {}

    static final List<String> TYPES = List.of("vv", "am", "dm", "sm", "ts", "ss", "ps", "se", "pl", "dl", "cc", "tx", "rx",
            "hx", "ux", "ix", "so", "eo", "io", "rv");
    static final List<String> NAMES = List.of("a", "b", "c", "m_1", "Z-9");

    static Arbitrary<String> number() {
        return Arbitraries.frequencyOf(
                Tuple.of(6, Arbitraries.integers().between(-3, 30).map(String::valueOf)),
                Tuple.of(6, Arbitraries.doubles().between(-10000, 10000).map(d -> String.format(java.util.Locale.ROOT, "%.4f", d))),
                Tuple.of(2, Arbitraries.doubles().map(d -> Double.toString(d))),
                Tuple.of(3, Arbitraries.of("9999.9999", "-9999.9999", "0.0001", "-0.0001", "0", "-0", "1", "1e-300", "1e308",
                        "-1e308", "1.7976931348623157e308", "2e308", "4.9e-324", "1e-400", "NaN", "Infinity", "-Infinity",
                        "0x1p3", "1.5e", "--1", "+.5", "5.", ".5", "1e+", "1e99999", "1E-99999", "000000000000000000000001",
                        "123456789012345678901234567890", "0.0000000000000000000000000001", "1_0", "1,5", "\u0661",
                        "1d", "1f", "0.1.2", "+", "-", "e5")),
                Tuple.of(1, Arbitraries.strings().ofMaxLength(8)));
    }

    static Arbitrary<String> index() {
        return Arbitraries.frequencyOf(
                Tuple.of(8, Arbitraries.integers().between(0, 24).map(String::valueOf)),
                Tuple.of(1, Arbitraries.of("-1", "+3", "3.0", "2147483647", "2147483648", "9223372036854775807",
                        "99999999999999999999999", "", "x", "1e2")));
    }

    static Arbitrary<String> field() {
        return Arbitraries.frequencyOf(
                Tuple.of(6, number()), Tuple.of(3, index()),
                Tuple.of(2, Arbitraries.of(NAMES)),
                Tuple.of(2, Arbitraries.of("d", "s", "a", "x", "X", "h", "dd", "?", "9bad", "a.b", "\u00e9")),
                Tuple.of(1, Arbitraries.strings().withCharRange('\u0000', '\u00ff').ofMaxLength(12)));
    }

    static Arbitrary<String> type() {
        return Arbitraries.frequencyOf(
                Tuple.of(12, Arbitraries.of(TYPES)),
                Tuple.of(1, Arbitraries.of("##", "## comment ## vv 1 2 3", "#", "zz", "VV", "v", "vvv", "", "\u0000\u0001", "ss1")),
                Tuple.of(1, Arbitraries.strings().ofMaxLength(4)));
    }

    static int arity(String type) {
        return switch (type) {
            case "vv" -> 6;
            case "am", "dm", "ts", "tx", "rx" -> 3;
            case "sm" -> 4;
            case "se" -> 5;
            case "pl", "dl" -> 2;
            case "hx" -> 12;
            case "ux", "ix" -> 0;
            default -> 1;
        };
    }

    /** One line: a type and, mostly, the right number of fields for it. */
    static Arbitrary<String> line() {
        Arbitrary<String> sep = Arbitraries.of(" ", " ", " ", "\t", "  ", " \t ");
        return type().flatMap(t -> {
            int n = arity(t);
            Arbitrary<Integer> count = Arbitraries.frequencyOf(
                    Tuple.of(8, Arbitraries.just(n)), Tuple.of(2, Arbitraries.integers().between(0, Math.max(0, n - 1))),
                    Tuple.of(1, Arbitraries.integers().between(n + 1, n + 4)), Tuple.of(1, Arbitraries.just(70)));
            Arbitrary<String> f = fieldsFor(t);
            return count.flatMap(c -> Combinators.combine(f.list().ofSize(c), sep.list().ofSize(c + 2))
                    .as((fields, seps) -> {
                        StringBuilder sb = new StringBuilder();
                        if (seps.get(0).length() > 1) sb.append(seps.get(0)); // sometimes leading white space
                        sb.append(t);
                        for (int i = 0; i < fields.size(); i++) sb.append(seps.get(i + 1)).append(fields.get(i));
                        if (seps.get(c + 1).equals("\t")) sb.append('\t'); // sometimes trailing white space
                        return sb.toString();
                    }));
        });
    }

    private static Arbitrary<String> fieldsFor(String type) {
        return switch (type) {
            case "ts", "ss", "ps", "cc", "rv" -> Arbitraries.frequencyOf(Tuple.of(6, index()), Tuple.of(1, field()));
            case "so", "io" -> Arbitraries.frequencyOf(Tuple.of(8, Arbitraries.of(NAMES)), Tuple.of(1, field()));
            case "eo" -> Arbitraries.frequencyOf(Tuple.of(4, Arbitraries.of("h", "x")), Tuple.of(1, field()));
            case "se" -> Arbitraries.frequencyOf(Tuple.of(3, Arbitraries.of("d", "s", "a", "x", "2", "1000000000")),
                    Tuple.of(1, field()));
            default -> Arbitraries.frequencyOf(Tuple.of(6, number()), Tuple.of(1, field()));
        };
    }

    /** A scene: up to 80 lines, each ended by LF, CRLF, a lone CR or (last) nothing. */
    static Arbitrary<byte[]> scene() {
        Arbitrary<String> end = Arbitraries.frequencyOf(Tuple.of(12, Arbitraries.just("\n")), Tuple.of(3, Arbitraries.just("\r\n")),
                Tuple.of(1, Arbitraries.just("\r")), Tuple.of(1, Arbitraries.just("\n\n")));
        return Combinators.combine(line().list().ofMaxSize(80), end.list().ofSize(80), Arbitraries.of(true, false))
                .as((lines, ends, finalEnd) -> {
                    StringBuilder sb = new StringBuilder();
                    for (int i = 0; i < lines.size(); i++) {
                        sb.append(lines.get(i));
                        if (i < lines.size() - 1 || finalEnd) sb.append(ends.get(i));
                    }
                    return sb.toString().getBytes(StandardCharsets.ISO_8859_1);
                });
    }

    /** A mutation applied at a relative position with some random bytes. */
    record Mutation(int op, double at, double span, byte[] bytes) {
        byte[] apply(byte[] in) {
            int n = in.length, p = (int) (at * n), q = Math.min(n, p + (int) (span * Math.min(n, 64)) + 1);
            ByteArrayOutputStream out = new ByteArrayOutputStream(n + 64);
            switch (op) {
                case 0 -> { out.write(in, 0, p); out.write(in, q, n - q); } // delete a range
                case 1 -> { out.write(in, 0, p); out.writeBytes(bytes); out.write(in, p, n - p); } // insert binary bytes
                case 2 -> { out.write(in, 0, q); out.write(in, p, q - p); out.write(in, p, q - p); out.write(in, q, n - q); } // duplicate
                case 3 -> out.write(in, 0, p); // truncate
                case 4 -> { // overwrite bytes in place
                    byte[] c = in.clone();
                    for (int i = 0; i < bytes.length && p + i < n; i++) c[p + i] = bytes[i];
                    out.writeBytes(c);
                }
                case 5 -> { // a very long line: 100 000 characters, or 5 000 fields
                    out.write(in, 0, p);
                    String filler = bytes.length % 2 == 0 ? "9".repeat(100_000) : "vv" + " 1.5".repeat(5_000);
                    out.writeBytes(filler.getBytes(StandardCharsets.ISO_8859_1));
                    out.write(in, p, n - p);
                }
                default -> { out.write(in, 0, p); out.write(0); out.write('\r'); out.write(in, p, n - p); } // NUL and a stray CR
            }
            return out.toByteArray();
        }
    }

    static Arbitrary<Mutation> mutation() {
        return Combinators.combine(Arbitraries.integers().between(0, 6), Arbitraries.doubles().between(0, 1),
                Arbitraries.doubles().between(0, 1), Arbitraries.bytes().array(byte[].class).ofMaxSize(16))
                .as(Mutation::new);
    }

    /** A generated scene with one to six mutations applied. */
    static Arbitrary<byte[]> mutatedScene() {
        return Combinators.combine(scene(), mutation().list().ofMinSize(1).ofMaxSize(6)).as((s, ms) -> {
            byte[] b = s;
            for (Mutation m : ms) b = m.apply(b);
            return b;
        });
    }

    /** Raw bytes, with line ends and the bytes of known line types over-represented. */
    static Arbitrary<byte[]> rawBytes() {
        Arbitrary<Byte> b = Arbitraries.frequencyOf(Tuple.of(6, Arbitraries.bytes()),
                Tuple.of(2, Arbitraries.of((byte) '\n', (byte) '\r', (byte) ' ', (byte) '\t')),
                Tuple.of(2, Arbitraries.of("vsatcdphxuiorem0123456789.-e#".toCharArray()).map(c -> (byte) c.charValue())));
        return b.list().ofMaxSize(600).map(l -> {
            byte[] out = new byte[l.size()];
            for (int i = 0; i < out.length; i++) out[i] = l.get(i);
            return out;
        });
    }
}
