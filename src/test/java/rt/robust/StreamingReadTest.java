package rt.robust;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.lang.management.ManagementFactory;
import org.junit.jupiter.api.Test;
import rt.parse.ReadResult;
import rt.parse.SceneReader;

/**
 * The reader streams (RTS-SPEC §1: read once, front to back): skipping a million comment
 * lines allocates almost nothing (no String or array per line), and the scene read from a
 * million mixed lines holds only its data. Allocation is measured per thread with HotSpot's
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
    void aMillionMixedLinesAllocateInProportionToTheSceneNotTheText() throws IOException {
        SceneTextStream in = new SceneTextStream(1_000_000, false);
        long before = allocated();
        ReadResult r = SceneReader.read(in);
        long used = allocated() - before;
        int vertices = r.scene().vertices().count();
        long surfaces = r.scene().root().placedSurfaceCount();
        System.out.printf("streaming: 10^6 mixed lines (%d MB of text, %d vertices, %d surfaces) read with %d MB allocated%n",
                in.bytes() >> 20, vertices, surfaces, used >> 20);
        assertThat(r.diagnostics()).isEmpty();
        assertThat(vertices).isGreaterThan(400_000);
        // the vertex array (48 bytes a vertex, doubled as it grows) and one small surface record each
        assertThat(used).as("bytes allocated while reading").isLessThan(200L * vertices + 300L * surfaces + (16L << 20));
    }
}
