package rt.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@code --output-dir DIR}: one process, one image per FILE, each the bytes of a separate run. */
class BatchTest {
    @TempDir Path tmp;
    final ByteArrayOutputStream err = new ByteArrayOutputStream();

    int run(String... args) {
        err.reset();
        return Main.run(args, new PrintStream(err, true, StandardCharsets.UTF_8));
    }

    String err() { return err.toString(StandardCharsets.UTF_8); }

    Path scene(String name, String text) throws IOException { return Files.writeString(tmp.resolve(name), text); }

    static List<Path> rts(Path dir) throws IOException {
        try (Stream<Path> s = Files.list(dir)) {
            return s.filter(p -> p.toString().endsWith(".rts")).sorted().toList();
        }
    }

    /** rt in a JVM of its own (a really separate run, cold JIT included), as the test's classpath has it. */
    static void separateRun(List<String> options, Path scene, Path out) throws IOException, InterruptedException {
        List<String> cmd = new ArrayList<>(List.of(Path.of(System.getProperty("java.home"), "bin", "java").toString(),
                "-Djava.awt.headless=true", "-cp", System.getProperty("java.class.path"), "rt.cli.Main"));
        cmd.addAll(options);
        cmd.addAll(List.of("-o", out.toString(), scene.toString()));
        Process p = new ProcessBuilder(cmd).redirectErrorStream(true).start();
        String said = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
        assertThat(p.waitFor(120, TimeUnit.SECONDS)).isTrue();
        assertThat(p.exitValue()).as("separate run of %s: %s", scene, said).isZero();
    }

    void assertBatchIsSeparateRuns(List<String> options, List<Path> scenes) throws Exception {
        Path dir = tmp.resolve("batch-" + System.nanoTime());
        List<String> args = new ArrayList<>(options);
        args.addAll(List.of("--output-dir", dir.toString()));
        for (Path s : scenes) args.add(s.toString());
        assertThat(run(args.toArray(String[]::new))).as("batch; stderr:%n%s", err()).isZero();
        for (Path s : scenes) {
            String name = s.getFileName().toString().replaceFirst("\\.rts$", "");
            Path alone = tmp.resolve("alone-" + name + ".png");
            separateRun(options, s, alone);
            assertThat(Files.readAllBytes(dir.resolve(name + ".png"))).as("%s: batch image, byte for byte the separate run's", name)
                    .isEqualTo(Files.readAllBytes(alone));
        }
    }

    @Test
    void theCourseSuiteInOneProcessIsByteForByteNineSeparateRuns() throws Exception {
        List<Path> course = new ArrayList<>(rts(Path.of("scenes", "course")));
        assertThat(course).hasSize(9);
        // the heaviest scene first, so that every other one is rendered by a JVM that has compiled the hot loops
        course.sort((a, b) -> Boolean.compare(!a.toString().contains("with-checks"), !b.toString().contains("with-checks")));
        assertBatchIsSeparateRuns(List.of(), course);
    }

    @Test
    void optionsApplyToEveryScene() throws Exception {
        // three of the project's scenes: models, nested instances, transforms, rebasing
        assertBatchIsSeparateRuns(List.of("--precise", "--spp", "4", "--size", "96x64"),
                List.of(Path.of("scenes", "showcase.rts"), Path.of("scenes", "messy.rts"), Path.of("scenes", "rebase.rts")));
    }

    @Test
    void messagesNameTheirFileAndTheStatusIsTheWorstScenes() throws IOException {
        Path good = scene("good.rts", "vv 0 0 -5 1 0 0\nss 0\n");
        Path bad = scene("bad.rts", "vv 0 0 -5 1 0 0\nnonsense\nss 0\n");
        Path missing = tmp.resolve("missing.rts");
        Path dir = tmp.resolve("new/out"); // made, parents too
        assertThat(run("--size", "8x8", "--output-dir", dir.toString(), good.toString(), missing.toString(), bad.toString()))
                .isEqualTo(ExitCode.IO);
        assertThat(dir.resolve("good.png")).isRegularFile();
        assertThat(dir.resolve("bad.png")).isRegularFile();
        assertThat(dir.resolve("missing.png")).doesNotExist();
        assertThat(err()).contains(bad + ":2: warning: unknown line type 'nonsense'")
                .contains("rt: cannot read " + missing + ": no such file")
                .contains("2 of 3 images written; not written: " + missing + " (exit 3)");

        assertThat(run("--strict", "--size", "8x8", "--output-dir", dir.toString(), good.toString(), bad.toString()))
                .isEqualTo(ExitCode.INPUT_REJECTED);
        assertThat(err()).contains("rt: " + bad + ": --strict: 1 problem(s) in the input; no image written");
        assertThat(run("--size", "8x8", "--output-dir", dir.toString(), good.toString(), bad.toString())).isEqualTo(ExitCode.OK);
    }

    @Test
    void theWorstStatusOrdersInternalOverIoOverStrictOverOk() {
        assertThat(Batch.worse(ExitCode.OK, ExitCode.INPUT_REJECTED)).isEqualTo(ExitCode.INPUT_REJECTED);
        assertThat(Batch.worse(ExitCode.IO, ExitCode.INPUT_REJECTED)).isEqualTo(ExitCode.IO);
        assertThat(Batch.worse(ExitCode.IO, ExitCode.INTERNAL)).isEqualTo(ExitCode.INTERNAL);
        assertThat(Batch.worse(ExitCode.OK, ExitCode.OK)).isEqualTo(ExitCode.OK);
    }

    @Test
    void badBatchCommandLinesAreUsageErrors() throws IOException {
        Path a = scene("a.rts", "ss 0\n");
        Files.createDirectories(tmp.resolve("sub"));
        Path sameName = scene("sub/a.rts", "ss 0\n");
        String dir = tmp.resolve("out").toString();
        assertThat(run("--output-dir", dir, a.toString(), sameName.toString())).isEqualTo(ExitCode.USAGE);
        assertThat(err()).contains(a + " and " + sameName + " would both be written to");
        assertThat(tmp.resolve("out")).doesNotExist();
        assertThat(run("--output-dir", dir, "-o", tmp.resolve("x.png").toString(), a.toString())).isEqualTo(ExitCode.USAGE);
        assertThat(err()).contains("cannot be used with -o");
        assertThat(run("--output-dir", dir, "--window", a.toString())).isEqualTo(ExitCode.USAGE);
        assertThat(err()).contains("cannot be used with --window");
        assertThat(run("--output-dir", dir)).isEqualTo(ExitCode.USAGE);
        assertThat(err()).contains("needs the scene FILEs");
    }

    @Test
    void aNameIsTheFileNameWithoutRts() {
        assertThat(Batch.name(Path.of("scenes/course/1s.rts"))).isEqualTo("1s");
        assertThat(Batch.name(Path.of("a.b.rts"))).isEqualTo("a.b");
        assertThat(Batch.name(Path.of("scene.txt"))).isEqualTo("scene.txt");
    }
}
