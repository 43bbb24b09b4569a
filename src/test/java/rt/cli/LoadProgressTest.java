package rt.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import org.junit.jupiter.api.Test;
import rt.accel.SceneGeometry;
import rt.parse.SceneReader;
import rt.scene.Scene;

class LoadProgressTest {
    @Test
    void aLoadThatTakesOverASecondShowsReadingThenBuildingAndClearsThem() throws Exception {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        LoadProgress p = new LoadProgress(new PrintStream(out, true, StandardCharsets.UTF_8), 1000);
        p.accept(100);
        assertThat(out.size()).as("nothing in the first second").isZero();
        Thread.sleep(ProgressBar.DELAY_NANOS / 1_000_000 + 50);
        p.accept(500);
        assertThat(out.toString(StandardCharsets.UTF_8)).isEqualTo(ProgressBar.line("reading", 50));
        StringBuilder text = new StringBuilder();
        rt.tools.GeneratorsAccess.sphere(text, 200_000);
        Scene s = SceneReader.read(text.toString()).scene();
        p.building(s);
        SceneGeometry.of(s);
        Thread.sleep(ProgressBar.DELAY_NANOS / 1_000_000 + 300); // the build's bar waits its own second
        p.finish();
        String shown = out.toString(StandardCharsets.UTF_8);
        assertThat(shown).contains("\rrt: building the BVH [").endsWith("\r");
        assertThat(shown.substring(shown.lastIndexOf("\rrt: building"))).contains("%");
    }

    @Test
    void fromAPipeItCountsMegabytes() throws Exception {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        LoadProgress p = new LoadProgress(new PrintStream(out, true, StandardCharsets.UTF_8), -1);
        Thread.sleep(ProgressBar.DELAY_NANOS / 1_000_000 + 50);
        p.accept(5L << 20);
        p.finish();
        assertThat(out.toString(StandardCharsets.UTF_8)).startsWith("\rrt: reading 5 MB").endsWith("\r");
    }

    @Test
    void triangleCountsEachModelOnce() {
        Scene s = SceneReader.read("vv 0 0 0 0 0 1\nvv 1 0 0 0 0 1\nvv 0 1 0 0 0 1\nso m\nts 0 1 2\nts 2 1 0\neo h\nio m\nio m\nts 0 1 2\n").scene();
        assertThat(LoadProgress.meshTriangles(s)).isEqualTo(3);
    }
}
