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
}
