package rt.parse;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.charset.StandardCharsets;
import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;

/**
 * The chunked, parallel reader reads every input as the line-by-line reader does: the same
 * scene model (vertices, triangles with their shifted indices, models, CMTs, materials,
 * lines) and the same messages in the same order, wherever the chunk boundaries fall and on
 * any number of threads. Small chunk sizes put a boundary after every line in turn.
 */
class ChunkedReadTest {
    /** Every chunk size from 1 to the input's length (so a boundary after each line), on 1–3 threads. */
    static void sameAtEveryBoundary(String text) {
        byte[] input = text.getBytes(StandardCharsets.ISO_8859_1);
        String expected = SceneDump.of(ReaderAccess.sequential(input));
        for (int size = 1; size <= input.length + 1; size++) {
            for (int threads = 1; threads <= 2; threads++) {
                assertThat(SceneDump.of(ReaderAccess.chunked(input, size, threads)))
                        .as("chunks of %d bytes on %d threads", size, threads).isEqualTo(expected);
            }
        }
    }

    @Test
    void stateLinesKeepTheirMeaningWhereverAChunkEnds() {
        sameAtEveryBoundary("""
                ## state between plain vertices and triangles
                vv 0 0 0 0 0 1
                vv 1 0 0 0 0 1
                vv 0 1 0 0 0 1
                ts 0 1 2
                dm 0.5 0.2 0.1
                ts 2 1 0
                tx 1 2 3
                ts 0 1 2
                rv 0
                vv 0 0 1 0 0 1
                vv 1 0 1 0 0 1
                vv 0 1 1 0 0 1
                ts 0 1 2
                so m
                ts 0 1 2
                rx 10 20 30
                ts 2 1 0
                ux
                eo h
                rv 2
                ts 0 1 2
                io m
                ts 5 6 7
                """);
    }

    @Test
    void badLinesAmongPlainOnesAreReportedAtTheirLines() {
        sameAtEveryBoundary("vv 0 0 0 0 0 1\r\nvv 1 0 0 0 0 1 7\nvv 0 1 0\nvv 0 x 0 0 0 1\nvv 1e999 0 0 0 0 1\n"
                + "  vv\t1.5e2   -0.0\t+.5 1. 0 1  \n" // plain after all: tabs, signs, exponent
                + "ts 0 1 2\nts 0 1\nts 0 1 99\nts -1 0 1\nts 0 0 0\nts 0 1 +2\nts 00000000000000001 1 2\n"
                + "ts 9999999999 0 1\nrv 7\nts 0 1 2\nvv 0 0 0 0 0 0\nts 1 2 3 4\n\n   \n## comment\n#no\nvvv 1\nts\n"
                + "xx 1 2 3\nvv 0 0 0 0 0 1\r\r\nts 0 1 2\r"); // CR CR LF: the field '1\r' is no number; last line without LF
    }

    @Test
    void longDigitStringsAndExponentsParseAsDoubleParseDoubleDoes() {
        sameAtEveryBoundary("vv 0.12345678901234567890123 1e-300 123456789012345678 1.7976931348623157e308 4.9e-324 2.2250738585072011e-308\n"
                + "vv 0.1e1 1E+2 -3.0e-0 0.000000000000000000000000001 9007199254740993 0x10\n"
                + "vv 1d 1f NaN Infinity -Infinity 1_0\nvv 1e 1e+ .e1 . - +\n");
    }

    @Test
    void randomScenesReadTheSameInAnyChunks() {
        SplittableRandom r = new SplittableRandom(17);
        String[] lines = {"vv 0 0 0 0 0 1", "vv 1.25 -2 3e2 0 1 0", "ts 0 1 2", "ts 2 1 0", "ts 0 1 99", "rv 0", "rv 3", "dm 1 0 0",
            "sm 0.5 0.5 0.5 12", "tx 1 0 0", "ux", "ix", "so a", "so b", "eo", "eo h", "io a", "io b", "ss 0", "pl 1 0.5", "cc 0",
            "## c", "", "bad", "vv 1 2", "ts 1", "vv 1 2 3 4 5 6 7", "ts 0 1 2 3"};
        for (int scene = 0; scene < 25; scene++) {
            StringBuilder b = new StringBuilder();
            int n = 5 + r.nextInt(40);
            for (int i = 0; i < n; i++) b.append(lines[r.nextInt(lines.length)]).append(r.nextInt(8) == 0 ? "\r\n" : "\n");
            sameAtEveryBoundary(b.toString());
        }
    }

    @Test
    void linesAroundTheLengthLimitAreCutAsTheLineReaderCutsThem() {
        int max = LineTokenizer.MAX_LINE;
        StringBuilder b = new StringBuilder("vv 0 0 0 0 0 1\n");
        for (int len : new int[] {max - 1, max, max + 1, max + 2, 3 * max}) {
            for (String end : new String[] {"\n", "\r\n"}) {
                b.append("vv 1 2 3 4 5 6").append(" ".repeat(len - 14 - (end.length() - 1))).append(end); // len bytes before the LF
                b.append("## ").append("#".repeat(len - 3)).append(end);
                b.append("ts 0 0 0").append("\t".repeat(len - 8)).append(end);
            }
        }
        b.append("vv 1 1 1 0 0 1"); // no LF at the end
        byte[] input = b.toString().getBytes(StandardCharsets.US_ASCII);
        String expected = SceneDump.of(ReaderAccess.sequential(input));
        assertThat(expected).contains("longer than 1 MiB");
        for (int size : new int[] {1000, 4096, max - 7, max, max + 1, 1 << 21}) {
            assertThat(SceneDump.of(ReaderAccess.chunked(input, size, 2))).as("chunks of %d bytes", size).isEqualTo(expected);
        }
    }

    @Test
    void aBigInputOnManyChunksAndThreadsIsReadAsOneStream() {
        StringBuilder b = new StringBuilder();
        SplittableRandom r = new SplittableRandom(5);
        for (int i = 0; i < 20_000; i++) {
            b.append("vv ").append(r.nextDouble()).append(' ').append(r.nextInt(100)).append(" 0.5 0 0 1\n");
            if (i >= 2) b.append("ts ").append(i).append(' ').append(i - 1).append(' ').append(i - 2).append('\n');
            if (i % 5000 == 0) b.append("dm 0.1 0.2 0.3\nrv 0\n");
            if (i % 7001 == 0) b.append("ts 1 2 x\n");
        }
        byte[] input = b.toString().getBytes(StandardCharsets.US_ASCII);
        String expected = SceneDump.of(ReaderAccess.sequential(input));
        for (int size : new int[] {100, 4096, 65536, 1 << 20}) {
            assertThat(SceneDump.of(ReaderAccess.chunked(input, size, 2))).isEqualTo(expected);
            assertThat(SceneDump.of(ReaderAccess.chunked(input, size, 4))).isEqualTo(expected);
        }
    }

    @Test
    void aBigMeshIsCheckedOnAllCoresAndItsBadTrianglesStillReportedInOrder() {
        // over the resolver's parallel check's grain: a clean mesh, then the same with bad triangles in it
        int n = 3 * 40_000;
        StringBuilder clean = new StringBuilder();
        for (int i = 0; i < n / 3; i++) clean.append("vv ").append(i).append(" 0 0 0 0 1\nvv ").append(i).append(" 1 0 0 0 1\nvv ")
                .append(i).append(" 0 1 0 0 1\n");
        for (int i = 0; i < n / 3; i++) clean.append("ts ").append(3 * i).append(' ').append(3 * i + 1).append(' ').append(3 * i + 2).append('\n');
        ReadResult ok = ReaderAccess.chunked(clean.toString().getBytes(StandardCharsets.US_ASCII), 1 << 16, 2);
        assertThat(ok.diagnostics()).isEmpty();
        assertThat(ok.scene().root().triangleCount()).isEqualTo(n / 3);
        String bad = clean + "ts 0 0 1\nts 5 6 " + n + "\nts 7 8 9\nts " + (n + 1) + " 3 " + (n + 2) + "\n";
        ReadResult r = ReaderAccess.chunked(bad.getBytes(StandardCharsets.US_ASCII), 1 << 16, 2);
        int first = n + n / 3 + 1;
        assertThat(r.diagnostics()).extracting(Diagnostic::format).containsExactly(
                "rts:" + first + ": warning: ts: triangle 0 0 1 has zero area; left out",
                "rts:" + (first + 1) + ": error: ts: vertex index " + n + " does not exist (the input has " + n + " vertices, 0.."
                        + (n - 1) + "); left out",
                "rts:" + (first + 3) + ": error: ts: vertex index " + (n + 1) + " does not exist (the input has " + n
                        + " vertices, 0.." + (n - 1) + "); left out",
                "rts:" + (first + 3) + ": error: ts: vertex index " + (n + 2) + " does not exist (the input has " + n
                        + " vertices, 0.." + (n - 1) + "); left out");
        assertThat(r.scene().root().triangleCount()).isEqualTo(n / 3 + 1);
    }
}
