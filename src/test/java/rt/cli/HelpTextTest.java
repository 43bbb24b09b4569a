package rt.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import org.junit.jupiter.api.Test;

/** The help kept from the build is picocli's rendering, whatever the machine's cores, coloured or not. */
class HelpTextTest {
    @Test
    void theKeptHelpIsPicocliRenderingForAnyNumberOfCores() {
        for (boolean ansi : new boolean[] {false, true}) {
            for (int threads : new int[] {1, 2, 7, 9, 10, 16, 64, 99, 100, 128, 999, 1000, 65536}) {
                assertThat(HelpText.rendered(ansi)).as("ansi %s, %d cores", ansi, threads)
                        .isNotNull().isEqualTo(HelpText.picocli(ansi, threads));
            }
        }
    }

    @Test
    void helpAndVersionAloneAreWrittenAsPicocliWritesThem() {
        for (String[] args : new String[][] {{"--help"}, {"-h"}, {"--version"}, {"-V"}}) {
            ByteArrayOutputStream out = new ByteArrayOutputStream();
            assertThat(Main.FastPath.helpOrVersion(args, new PrintStream(out, true, StandardCharsets.UTF_8))).isTrue();
            ByteArrayOutputStream picocli = new ByteArrayOutputStream(), err = new ByteArrayOutputStream();
            PrintStream e = new PrintStream(err, true, StandardCharsets.UTF_8);
            int status = Main.commandLine(new Main(e), new PrintStream(picocli, true, StandardCharsets.UTF_8), e).execute(args);
            assertThat(status).isZero();
            assertThat(out.toString(StandardCharsets.UTF_8)).as(String.join(" ", args))
                    .isEqualTo(picocli.toString(StandardCharsets.UTF_8)).isNotEmpty();
        }
        assertThat(Main.FastPath.helpOrVersion(new String[] {"--help", "--size", "8x8"}, System.out)).as("more than the one option").isFalse();
    }

}
