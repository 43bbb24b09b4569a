package rt.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import rt.parse.SceneReader;
import rt.scene.Scene;

/**
 * The command line on hostile input: --strict refuses any input with diagnostics (exit 1, no
 * image), everything else renders with messages in the FILE:LINE: format, and no stack trace
 * ever reaches standard error.
 */
class HostileCliTest {
    @TempDir Path dir;

    record Run(int code, String err, Path out, Path in) {
        /** A message line about the input file: FILE:LINE: warning|error: text. */
        boolean isMessage(String l) { return l.matches(java.util.regex.Pattern.quote(in.toString()) + ":\\d+: (warning|error): .*"); }
    }

    private Run run(String scene, String... options) throws IOException {
        return run(scene.getBytes(StandardCharsets.ISO_8859_1), options);
    }

    private Run run(byte[] scene, String... options) throws IOException {
        Path in = Files.write(dir.resolve("in-" + System.nanoTime() + ".rts"), scene);
        Path out = dir.resolve("out-" + System.nanoTime() + ".png");
        String[] args = new String[options.length + 4];
        System.arraycopy(options, 0, args, 0, options.length);
        args[options.length] = "--size";
        args[options.length + 1] = "16x16";
        args[options.length + 2] = "-o" + out;
        args[options.length + 3] = in.toString();
        ByteArrayOutputStream err = new ByteArrayOutputStream();
        int code = Main.run(args, new PrintStream(err, true, StandardCharsets.UTF_8));
        String text = err.toString(StandardCharsets.UTF_8);
        assertThat(text).doesNotContain("Exception").doesNotContain("\tat ").doesNotContain("Error:");
        return new Run(code, text, out, in);
    }

    static final String GOOD = "vv 0 0 -5 1 0 0\nss 0\nvv 0 5 0 0 0 0\npl 1 1\n";
    static final String BAD = GOOD + "zz what\nss 99\nvv 1 2 NaN 0 0 0\n";

    /** Models nested 24 deep, ten copies each (10²⁴ leaves from some 1250 lines): rendered, exit 0, no message. */
    @org.junit.jupiter.params.ParameterizedTest
    @org.junit.jupiter.params.provider.ValueSource(strings = {"none", "sphere", "triangle"})
    @org.junit.jupiter.api.Timeout(60)
    void deeplyNestedModelsRenderWithoutAMessage(String leaf) throws IOException {
        ByteArrayOutputStream scene = new ByteArrayOutputStream();
        assertThat(rt.tools.Generate.run(new String[] {"nested", "24", "10", leaf}, new PrintStream(scene), System.err, "generate")).isZero();
        Run r = run(scene.toByteArray(), "--strict");
        assertThat(r.code()).isZero();
        assertThat(r.err()).isEmpty();
        assertThat(Files.size(r.out())).isGreaterThan(0);
    }

    /**
     * Models nested 20 deep, ten copies each of a sphere and a plane: 10²⁰ planes asked for,
     * which every ray would test (2^20 of them once took over ten minutes at 512²). Each model
     * past the plane limit says so once; its instances keep their spheres.
     */
    @Test
    @org.junit.jupiter.api.Timeout(60)
    void nestedPlanesStopAtTheLimitWithAMessagePerModelAndTheSpheresStay() throws IOException {
        StringBuilder b = new StringBuilder("vv 0 0 5 0 0 -1\ncc 0\nvv 0 0 0 0.3 0 0\nvv 0 -2 0 0 1 0\nso m0\nss 1\nps 2\neo h\n");
        for (int k = 1; k <= 20; k++) {
            b.append("so m").append(k).append('\n');
            for (int c = 0; c < 10; c++) b.append("ix\nrx 0 ").append(36 * c).append(" 0\ntx 0.2 0 0\nhx 0.5 0 0 0 0 0.5 0 0 0 0 0.5 0\nio m")
                    .append(k - 1).append('\n');
            b.append("eo h\n");
        }
        Run r = run(b.append("ix\nio m20\n").toString());
        assertThat(r.code()).isZero();
        List<String> lines = r.err().lines().toList();
        // m4 is the first model past 2^12 planes (10⁴); m4 … m20 say so once each
        assertThat(lines).hasSize(17).allSatisfy(l -> assertThat(l).matches(r::isMessage).contains("placed without its planes"));
        Scene scene = SceneReader.read(Files.readString(r.in())).scene();
        assertThat(scene.root().placedPlaneCount()).isLessThanOrEqualTo(Scene.MAX_PLACED_PLANES);
        assertThat(scene.root().placedSurfaceCount()).as("10²⁰ spheres, the count held at the largest long").isEqualTo(Long.MAX_VALUE);
    }

    @Test
    @org.junit.jupiter.api.Timeout(60)
    void raysThatGiveUpOnCopiesTheyCannotTellApartAreReported() throws IOException {
        StringBuilder b = new StringBuilder("vv 0 0 5 0 0 -1\ncc 0\nvv 0 0 0 1 0 0\nso m0\nss 1\neo h\n");
        for (int k = 1; k <= 30; k++) b.append("so m").append(k).append("\nix\nio m").append(k - 1).append("\ntx 0.001 0 0\nio m")
                .append(k - 1).append("\neo h\n");
        Run r = run(b.append("ix\nio m30\n").toString());
        assertThat(r.code()).isZero();
        assertThat(r.err()).matches("rt: warning: \\d+ rays stopped after " + rt.accel.Intersector.LEVEL_BUDGET
                + " nested model instances each and kept the nearest surface found by then: .*\\R");
        assertThat(Files.size(r.out())).isGreaterThan(0);
    }

    @Test
    void strictRefusesAnInputWithDiagnosticsAndWritesNoImage() throws IOException {
        Run r = run(BAD, "--strict");
        assertThat(r.code()).isEqualTo(ExitCode.INPUT_REJECTED).isEqualTo(1);
        assertThat(Files.exists(r.out())).isFalse();
        assertThat(r.err()).contains(r.in() + ":5: warning:").contains(r.in() + ":6: error:").contains(r.in() + ":7: warning:")
                .contains("no image written");
    }

    @Test
    void strictAcceptsACleanInput() throws IOException {
        Run r = run(GOOD, "--strict");
        assertThat(r.code()).isZero();
        assertThat(Files.size(r.out())).isGreaterThan(0);
        assertThat(r.err()).isEmpty();
    }

    @Test
    void withoutStrictTheSameInputRendersWithItsMessages() throws IOException {
        Run r = run(BAD);
        assertThat(r.code()).isZero();
        assertThat(Files.size(r.out())).isGreaterThan(0);
        assertThat(r.err().lines()).hasSize(3).allMatch(r::isMessage);
    }

    @Test
    void binaryGarbageDeepNestingAndEmptyInputsAllRenderWithoutAStackTrace() throws IOException {
        byte[] garbage = new byte[20_000];
        new SplittableRandom(1).nextBytes(garbage);
        StringBuilder chain = new StringBuilder("vv 0 0 -5 0.5 0 0\nso m0\nss 0\neo h\n");
        for (int i = 1; i <= 5000; i++) chain.append("so m").append(i).append("\nio m").append(i - 1).append("\neo h\n");
        chain.append("io m5000\n");
        for (byte[] input : new byte[][] {garbage, chain.toString().getBytes(StandardCharsets.US_ASCII), new byte[0],
                "se d s a 1000000000 1\nsm 1 1 1 1\nvv 0 0 -1 0 0 1\nps 0\nvv 0 0 1 0 0 -1\nps 1\n".getBytes(StandardCharsets.US_ASCII)}) {
            Run r = run(input);
            assertThat(r.code()).isZero();
            assertThat(Files.size(r.out())).isGreaterThan(0);
            assertThat(r.err().lines()).allMatch(r::isMessage);
        }
        assertThat(run(garbage, "--strict").code()).isEqualTo(ExitCode.INPUT_REJECTED);
    }

    @Test
    void aMissingFileIsAnIoErrorWithAMessage() {
        ByteArrayOutputStream err = new ByteArrayOutputStream();
        int code = Main.run(new String[] {"-o" + dir.resolve("x.png"), dir.resolve("missing.rts").toString()},
                new PrintStream(err, true, StandardCharsets.UTF_8));
        assertThat(code).isEqualTo(ExitCode.IO);
        assertThat(err.toString(StandardCharsets.UTF_8)).contains("no such file").doesNotContain("Exception");
    }
}
