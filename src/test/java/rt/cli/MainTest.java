package rt.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.Path;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class MainTest {
    @TempDir Path tmp;
    final ByteArrayOutputStream err = new ByteArrayOutputStream();

    int run(String... args) {
        return Main.run(args, new PrintStream(err, true));
    }

    Path scene(String text) throws IOException {
        Path p = tmp.resolve("s" + System.nanoTime() + ".rts");
        Files.writeString(p, text);
        return p;
    }

    @Test
    void writesAPngOfTheAskedSize() throws IOException {
        Path out = tmp.resolve("out.png");
        assertThat(run("--size", "40x30", "-o", out.toString(), scene("vv 0 0 -5 1 0 0\nss 0\n").toString())).isZero();
        var img = ImageIO.read(out.toFile());
        assertThat(img.getWidth()).isEqualTo(40);
        assertThat(img.getHeight()).isEqualTo(30);
        assertThat(img.getRGB(20, 15) & 0xffffff).isNotZero();
        assertThat(err.toString()).isEmpty();
    }

    @Test
    void adaptiveSamplingSmoothsAnEdgeThatOneSampleLeavesHard() throws IOException {
        Path hard = tmp.resolve("hard.png"), soft = tmp.resolve("soft.png");
        String sphere = scene("se x x x 0 1\nam 1 1 1\nvv 0 0 -5 1 0 0\nss 0\n").toString();
        assertThat(run("--size", "32x32", "-o", hard.toString(), sphere)).isZero();
        assertThat(run("--size", "32x32", "--spp", "16", "--adaptive", "--threshold", "1", "-o", soft.toString(), sphere)).isZero();
        var a = ImageIO.read(hard.toFile());
        var b = ImageIO.read(soft.toFile());
        int partial = 0;
        for (int y = 0; y < 32; y++) {
            for (int x = 0; x < 32; x++) {
                int v = b.getRGB(x, y) & 0xff;
                assertThat(a.getRGB(x, y) & 0xff).isIn(0, 255);
                if (v > 0 && v < 255) partial++;
            }
        }
        assertThat(partial).as("grey pixels on the silhouette").isGreaterThan(10);
        assertThat(err.toString()).isEmpty();
    }

    @Test
    void aNegativeThresholdIsAUsageError() throws IOException {
        assertThat(run("--adaptive", "--threshold", "-1", "-o", tmp.resolve("x.png").toString(), scene("ss 0\n").toString()))
                .isEqualTo(ExitCode.USAGE);
        assertThat(err.toString()).contains("--threshold must be a number at least 0");
    }

    @Test
    void filesAreReadAsOneConcatenatedInput() throws IOException {
        Path out = tmp.resolve("out.png");
        Path a = scene("vv 0 0 -5 1 0 0\n"), b = scene("ss 0\nnonsense\n");
        assertThat(run("--size", "8x8", "-o", out.toString(), a.toString(), b.toString())).isZero();
        assertThat(err.toString()).contains(b + ":2: warning: unknown line type 'nonsense'");
        assertThat(ImageIO.read(out.toFile()).getRGB(4, 4) & 0xffffff).isNotZero();
    }

    @Test
    void standardInputMessagesKeepTheLineOfTheWholeInput() throws IOException {
        Path out = tmp.resolve("out.png");
        var saved = System.in;
        try {
            System.setIn(new java.io.ByteArrayInputStream("vv 0 0 -5 1 0 0\nss 0\nnonsense\n".getBytes(java.nio.charset.StandardCharsets.UTF_8)));
            assertThat(run("--size", "8x8", "-o", out.toString())).isZero();
        } finally {
            System.setIn(saved);
        }
        assertThat(err.toString()).isEqualTo("rts:3: warning: unknown line type 'nonsense'; line ignored" + System.lineSeparator());
    }

    @Test
    void inputProblemsArePrintedAndTheImageIsStillWritten() throws IOException {
        Path out = tmp.resolve("out.png");
        Path s = scene("vv 0 0 -5 1 0 0\nss 7\nss 0\n");
        assertThat(run("--size", "8x8", "-o", out.toString(), s.toString())).isZero();
        assertThat(err.toString()).startsWith(s + ":2: error: ss: vertex index 7 does not exist");
        assertThat(out).exists();
    }

    @Test
    void strictRefusesAnInputWithProblems() throws IOException {
        Path out = tmp.resolve("out.png");
        assertThat(run("--strict", "-o", out.toString(), scene("vv 0 0 -5 1 0 0\nss 7\n").toString()))
                .isEqualTo(ExitCode.INPUT_REJECTED);
        assertThat(out).doesNotExist();
        assertThat(err.toString()).contains("--strict");
        assertThat(run("--strict", "--size", "4x4", "-o", out.toString(), scene("vv 0 0 -5 1 0 0\nss 0\n").toString()))
                .isZero();
    }

    @Test
    void badCommandLinesExitWithUsage() {
        assertThat(run("--size", "0x5")).isEqualTo(ExitCode.USAGE);
        assertThat(run("--size", "big")).isEqualTo(ExitCode.USAGE);
        assertThat(run("--threads", "0", "-o", "x.png")).isEqualTo(ExitCode.USAGE);
        assertThat(run("--no-such-option")).isEqualTo(ExitCode.USAGE);
        assertThat(err.toString()).doesNotContain("Exception").doesNotContain("\tat ");
    }

    @Test
    void missingInputFileIsAnIoError() {
        assertThat(run("-o", tmp.resolve("o.png").toString(), tmp.resolve("missing.rts").toString())).isEqualTo(ExitCode.IO);
        assertThat(err.toString()).contains("missing.rts").doesNotContain("\tat ");
    }

    @Test
    void unwritableOutputIsAnIoError() throws IOException {
        assertThat(run("--size", "2x2", "-o", tmp.resolve("no/such/dir/o.png").toString(), scene("").toString()))
                .isEqualTo(ExitCode.IO);
        assertThat(err.toString()).contains("cannot write");
    }

    @Test
    void threadCountDoesNotChangeTheBytes() throws IOException {
        Path s = scene("vv 0 0 -5 1 0 0\nss 0\nvv 0 -1 0 0 1 0\nps 1\nvv 3 3 3 0 0 0\npl 2 1\n");
        Path one = tmp.resolve("1.png"), four = tmp.resolve("4.png");
        assertThat(run("--size", "97x61", "--threads", "1", "-o", one.toString(), s.toString())).isZero();
        assertThat(run("--size", "97x61", "--threads", "4", "-o", four.toString(), s.toString())).isZero();
        assertThat(Files.readAllBytes(four)).isEqualTo(Files.readAllBytes(one));
    }

    @Test
    void versionAndHelp() {
        assertThat(run("--version")).isZero();
        assertThat(run("--help")).isZero();
    }

    @Test
    void optionsThatWouldHaveNoEffectSaySo() throws IOException {
        Path s = scene("vv 0 0 -5 1 0 0\nss 0\n"), out = tmp.resolve("o.png");
        assertThat(run("--threshold", "3", "--size", "8x8", "-o", out.toString(), s.toString())).isZero();
        assertThat(err.toString()).contains("--threshold has no effect without --adaptive");
        assertThat(run("--adaptive", "--spp", "10", "--size", "8x8", "-o", out.toString(), s.toString())).isZero();
        assertThat(err.toString()).contains("at most 4 samples per pixel, not 10");
    }

    @Test
    void adaptiveWithoutSppStillRefines() throws IOException {
        Path s = scene("vv 0 0 -5 1 0 0\nss 0\n"), one = tmp.resolve("1.png"), adaptive = tmp.resolve("a.png");
        assertThat(run("--size", "32x32", "-o", one.toString(), s.toString())).isZero();
        assertThat(run("--adaptive", "--size", "32x32", "-o", adaptive.toString(), s.toString())).isZero();
        assertThat(Files.readAllBytes(adaptive)).isNotEqualTo(Files.readAllBytes(one)); // the sphere's edge is smoothed
        assertThat(err.toString()).isEmpty();
    }

    /** The input and output are opened with java.io where they can be: where they cannot, the messages are those of java.nio.file, as before. */
    @Test
    void filesThatCannotBeOpenedAreReportedAsNioReportsThem() throws IOException {
        Path sceneFile = scene("vv 0 0 -5 1 0 0\nss 0\n");
        Path missingDir = tmp.resolve("nowhere").resolve("out.png");
        assertThat(run("-o", missingDir.toString(), sceneFile.toString())).isEqualTo(ExitCode.IO);
        assertThat(err.toString()).isEqualTo("rt: cannot write the image to " + missingDir + ": " + missingDir + System.lineSeparator());
        err.reset();
        Path folder = Files.createDirectory(tmp.resolve("folder"));
        assertThat(run("-o", folder.toString(), sceneFile.toString())).isEqualTo(ExitCode.IO);
        assertThat(err.toString()).isEqualTo("rt: cannot write the image to " + folder + ": " + folder + ": Is a directory" + System.lineSeparator());
        err.reset();
        assertThat(run("-o", tmp.resolve("x.png").toString(), folder.toString())).isEqualTo(ExitCode.IO);
        assertThat(err.toString()).isEqualTo("rt: cannot read the input: Is a directory" + System.lineSeparator());
        err.reset();
        assertThat(run("-o", tmp.resolve("x.png").toString(), tmp.resolve("missing.rts").toString())).isEqualTo(ExitCode.IO);
        assertThat(err.toString()).isEqualTo("rt: cannot read " + tmp.resolve("missing.rts") + ": no such file" + System.lineSeparator());
    }
}
