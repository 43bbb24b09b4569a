package rt.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import org.junit.jupiter.api.Test;

class ProgressBarTest {
    @Test
    void aShortRenderDrawsNothing() {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        ProgressBar bar = new ProgressBar(new PrintStream(out), 10);
        for (int i = 1; i <= 10; i++) bar.accept(i);
        bar.finish();
        assertThat(out.size()).isZero();
    }

    @Test
    void theBarFillsWithThePercentage() {
        assertThat(ProgressBar.line(0)).isEqualTo("\rrt: rendering [" + " ".repeat(30) + "] 0%");
        assertThat(ProgressBar.line(50)).isEqualTo("\rrt: rendering [" + "#".repeat(15) + " ".repeat(15) + "] 50%");
        assertThat(ProgressBar.line(100)).isEqualTo("\rrt: rendering [" + "#".repeat(30) + "] 100%");
    }
}
