package rt.robust;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.lang.management.ManagementFactory;
import org.junit.jupiter.api.Test;
import rt.parse.ReadResult;
import rt.parse.SceneReader;

/**
 * The reader streams (RTS-SPEC §1: read once, front to back): skipping a million comment
 * lines allocates almost nothing (no String or array per line, no copy of the text), and a
 * million mixed lines are read whole. Allocation is measured per thread with HotSpot's
 * {@code com.sun.management.ThreadMXBean}, which is exact and independent of the GC.
 */
class StreamingReadTest {
    private static long allocated() {
        return ((com.sun.management.ThreadMXBean) ManagementFactory.getThreadMXBean()).getCurrentThreadAllocatedBytes();
    }

    @Test
    void skippingAMillionCommentLinesAllocatesAlmostNothing() throws IOException {
        SceneTextStream in = new SceneTextStream(1_000_000, true);
        long before = allocated();
        ReadResult r = SceneReader.read(in);
        long used = allocated() - before;
        System.out.printf("streaming: 10^6 comment lines (%d MB of text) read with %d KB allocated%n", in.bytes() >> 20, used >> 10);
        assertThat(r.lines()).isEqualTo(1_000_000);
        assertThat(r.diagnostics()).isEmpty();
        assertThat(in.bytes()).isGreaterThan(70_000_000);
        assertThat(used).as("bytes allocated while reading").isLessThan(2_000_000);
    }

    @Test
    void aMillionMixedLinesAreReadInOnePassWithEveryElementKept() throws IOException {
        // the memory figures for big inputs come from BigSceneBenchmark (allocation depends on JIT state)
        SceneTextStream in = new SceneTextStream(1_000_000, false);
        ReadResult r = SceneReader.read(in);
        assertThat(r.diagnostics()).isEmpty();
        assertThat(r.lines()).isEqualTo(1_000_000);
        assertThat(r.scene().vertices().count()).isGreaterThan(400_000);
        assertThat(r.scene().root().placedSurfaceCount()).isGreaterThan(300_000);
    }

    @Test
    void aLineOfHundredsOfMegabytesIsSkippedNotStored() throws IOException {
        // a 200 MB comment line, then a 200 MB vertex line, then a sphere: memory must not follow the line length
        byte[] head = "## ".getBytes(java.nio.charset.StandardCharsets.US_ASCII);
        java.io.InputStream in = new java.io.SequenceInputStream(java.util.Collections.enumeration(java.util.List.of(
                new java.io.ByteArrayInputStream(head), repeated((byte) 'x', 200_000_000),
                new java.io.ByteArrayInputStream("\nvv 0 0 -5 1 0 0 ".getBytes(java.nio.charset.StandardCharsets.US_ASCII)),
                repeated((byte) '7', 200_000_000),
                new java.io.ByteArrayInputStream("\nvv 0 0 -5 1 0 0\nss 0\n".getBytes(java.nio.charset.StandardCharsets.US_ASCII)))));
        long before = allocated();
        ReadResult r = SceneReader.read(in);
        long used = allocated() - before;
        System.out.printf("streaming: two 200 MB lines read with %d KB allocated%n", used >> 10);
        assertThat(used).isLessThan(8_000_000);
        assertThat(r.lines()).isEqualTo(4);
        assertThat(r.diagnostics()).singleElement().satisfies(d -> {
            assertThat(d.line()).isEqualTo(2);
            assertThat(d.text()).contains("longer than");
        });
        assertThat(r.scene().root().surfaces()).hasSize(1);
    }

    /** n copies of one byte, produced on demand. */
    private static java.io.InputStream repeated(byte b, long n) {
        return new java.io.InputStream() {
            long left = n;

            @Override
            public int read() { return left-- > 0 ? b & 0xff : -1; }

            @Override
            public int read(byte[] buf, int off, int len) {
                if (left <= 0) return -1;
                int k = (int) Math.min(len, left);
                java.util.Arrays.fill(buf, off, off + k, b);
                left -= k;
                return k;
            }
        };
    }
}
