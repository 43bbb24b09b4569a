package rt.cli;

import static org.assertj.core.api.Assertions.assertThat;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.awt.GraphicsEnvironment;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class MainWindowOptionTest {
    @TempDir Path dir;
    private final ByteArrayOutputStream err = new ByteArrayOutputStream();

    private int run(String... args) {
        return Main.run(args, new PrintStream(err, true, StandardCharsets.UTF_8));
    }

    private Path scene() throws IOException {
        return Files.writeString(dir.resolve("s.rts"), "vv 0 0 -5 1 0 0\nss 0\n");
    }

    @Test
    void windowAndOutputTogetherIsAUsageError() throws IOException {
        assertThat(run("--window", "-o", dir.resolve("x.png").toString(), scene().toString())).isEqualTo(ExitCode.USAGE);
        assertThat(err.toString(StandardCharsets.UTF_8)).contains("--window", "-o");
        assertThat(dir.resolve("x.png")).doesNotExist();
    }

    @Test
    void withADisplayWindowOpensAndReturnsZeroWhenClosed() throws Exception {
        assumeTrue(!GraphicsEnvironment.isHeadless(), "no display: run under Xvfb (DISPLAY set)");
        Path scene = scene();
        int[] status = {-1};
        Thread cli = new Thread(() -> status[0] = run("--window", "--size", "64x48", scene.toString()));
        cli.start();
        java.awt.Frame shown = null;
        for (long end = System.nanoTime() + 30_000_000_000L; shown == null && System.nanoTime() < end; Thread.sleep(20)) {
            for (java.awt.Frame f : java.awt.Frame.getFrames()) {
                if (f.isShowing() && f.getTitle().startsWith("rt |")) shown = f;
            }
        }
        assertThat(shown).as("the window; status %d, stderr: %s", status[0], err).isNotNull();
        assertThat(cli.isAlive()).as("rt waits while the window is open").isTrue();
        java.awt.Frame window = shown;
        javax.swing.SwingUtilities.invokeAndWait(window::dispose);
        cli.join(10_000);
        assertThat(cli.isAlive()).isFalse();
        assertThat(status[0]).isEqualTo(ExitCode.OK);
    }

    @Test
    void theWindowFollowsItsFileAndListsTheMessagesOfEachSave() throws Exception {
        assumeTrue(!GraphicsEnvironment.isHeadless(), "no display: run under Xvfb (DISPLAY set)");
        Path scene = scene();
        Thread cli = new Thread(() -> run("--window", "--size", "64x48", scene.toString()));
        cli.start();
        java.awt.Frame shown = null;
        for (long end = System.nanoTime() + 30_000_000_000L; shown == null && System.nanoTime() < end; Thread.sleep(20)) {
            for (java.awt.Frame f : java.awt.Frame.getFrames()) {
                if (f.isShowing() && f.getTitle().startsWith("rt |")) shown = f;
            }
        }
        assertThat(shown).as("the window; stderr: %s", err).isNotNull();
        Files.writeString(scene, "vv 0 0 -5 1 0 0\nss 0\nss 4\n");
        java.awt.Frame window = shown;
        for (long end = System.nanoTime() + 30_000_000_000L; !window.getTitle().contains("1 error") && System.nanoTime() < end; ) {
            Thread.sleep(20);
        }
        assertThat(window.getTitle()).contains("save not shown: 1 error");
        assertThat(err.toString(StandardCharsets.UTF_8)).contains(scene + " changed: reading the scene again",
                scene + ":3: error: ss: vertex index 4", "this save is not shown");
        javax.swing.SwingUtilities.invokeAndWait(window::dispose);
        cli.join(10_000);
        assertThat(cli.isAlive()).isFalse();
    }

    @Test
    void withoutADisplayWindowSaysSoAndExitsThree() throws IOException {
        assumeTrue(GraphicsEnvironment.isHeadless(), "a display is there: ViewWindowTest covers the window");
        assertThat(run("--window", scene().toString())).isEqualTo(ExitCode.IO);
        assertThat(err.toString(StandardCharsets.UTF_8)).contains("--window cannot open a window").doesNotContain("Exception");
    }
}
