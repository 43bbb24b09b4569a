package rt.scene;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;

class ChunksTest {
    @Test
    void chunksTileTheIndicesWithoutGapsOrOverlaps() {
        int chunk = 0, offset = -1, wrong = 0;
        for (int i = 0; i < 5 * Chunks.LARGEST; i++) {
            int c = Chunks.chunk(i), o = Chunks.offset(i);
            boolean next = c == chunk ? o == offset + 1 : c == chunk + 1 && o == 0 && offset == Chunks.length(chunk) - 1;
            if (!next) wrong++;
            chunk = c;
            offset = o;
        }
        assertThat(wrong).isZero();
        assertThat(Chunks.length(chunk)).isEqualTo(Chunks.LARGEST);
    }

    @Test
    void intAndDoubleChunksGiveBackWhatWasAdded() {
        IntChunks ints = new IntChunks();
        DoubleChunks doubles = new DoubleChunks();
        int n = 3 * Chunks.LARGEST + 12345;
        for (int i = 0; i < n; i++) {
            ints.add(i * 31);
            doubles.add(i * 0.5);
        }
        assertThat(ints.size()).isEqualTo(n);
        assertThat(doubles.size()).isEqualTo(n);
        for (int i = 0; i < n; i += 997) {
            assertThat(ints.get(i)).isEqualTo(i * 31);
            assertThat(doubles.get(i)).isEqualTo(i * 0.5);
        }
        ints.set(n - 1, -7);
        ints.truncate(n - 1);
        ints.add(5);
        assertThat(ints.get(n - 1)).isEqualTo(5);
        assertThatThrownBy(() -> ints.truncate(n + 1)).isInstanceOf(IndexOutOfBoundsException.class);
    }

    @Test
    void runsGiveBackWhatWasAddedLongRunsOrShort() {
        SplittableRandom r = new SplittableRandom(1);
        for (int step = 0; step <= 1; step++) {
            for (int meanRun : new int[] {1, 2, 50, 100_000}) {
                IntRuns runs = new IntRuns(step);
                int n = 300_000;
                int[] expected = new int[n];
                int v = 0;
                for (int i = 0; i < n; i++) {
                    v = r.nextInt(meanRun) == 0 ? r.nextInt(1000) : v + step;
                    expected[i] = v;
                    runs.add(v);
                }
                assertThat(runs.size()).isEqualTo(n);
                int wrong = 0;
                for (int i = 0; i < n; i++) if (runs.get(i) != expected[i]) wrong++;
                assertThat(wrong).as("step %d, runs of about %d", step, meanRun).isZero();
            }
        }
        assertThatThrownBy(() -> new IntRuns(0).get(0)).isInstanceOf(IndexOutOfBoundsException.class);
    }
}
