package rt.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import rt.parse.ReadResult;
import rt.parse.SceneReader;
import rt.tools.Generate;

/** {@code rt generate} and {@code rt stage}: doors into rt.tools that write what the old entry wrote, and say what is wrong. */
class ToolCommandsTest {
    @TempDir Path tmp;

    record Run(int rc, String out, String err) {}

    static Run rt(String... args) {
        ByteArrayOutputStream out = new ByteArrayOutputStream(), err = new ByteArrayOutputStream();
        int rc = Main.run(args, new PrintStream(out, true, StandardCharsets.UTF_8), new PrintStream(err, true, StandardCharsets.UTF_8));
        return new Run(rc, out.toString(StandardCharsets.UTF_8), err.toString(StandardCharsets.UTF_8));
    }

    /** The old entry, {@code java -cp rt.jar rt.tools.Generate ARGS...}. */
    static Run oldEntry(String... args) {
        ByteArrayOutputStream out = new ByteArrayOutputStream(), err = new ByteArrayOutputStream();
        int rc = Generate.run(args, new PrintStream(out, true, StandardCharsets.UTF_8), new PrintStream(err, true, StandardCharsets.UTF_8), "generate");
        return new Run(rc, out.toString(StandardCharsets.UTF_8), err.toString(StandardCharsets.UTF_8));
    }

    @Test
    void generateWritesWhatTheOldEntryWrote() {
        for (String[] args : new String[][] {{"checkerboard", "6"}, {"sphere", "300"}, {"spheres", "20", "7"}, {"instances", "3", "100", "2"},
            {"knot", "2000"}}) {
            String[] line = new String[args.length + 1];
            line[0] = "generate";
            System.arraycopy(args, 0, line, 1, args.length);
            Run now = rt(line), before = oldEntry(args);
            assertThat(now.rc()).as(now.err()).isZero();
            assertThat(now.out()).as(String.join(" ", args)).isNotEmpty().isEqualTo(before.out());
            assertThat(now.err()).isEmpty();
        }
    }

    @Test
    void generateObjTakesItsOptionsAmongTheArguments() throws IOException {
        Path obj = knot(800);
        Run staged = rt("generate", "obj", "--stage", "--up=-z", "--turn", "-30", obj.toString());
        assertThat(staged.rc()).as(staged.err()).isZero();
        assertThat(staged.out()).isEqualTo(oldEntry("obj", "--stage", "--up=-z", "--turn", "-30", obj.toString()).out());
        assertThat(staged.out()).isNotEqualTo(rt("generate", "obj", "--stage", obj.toString()).out());
    }

    @Test
    void generateUsageErrorsExit2WithTheMessageAndTheUsage() {
        Run bad = rt("generate", "sphere", "x");
        assertThat(bad.rc()).isEqualTo(ExitCode.USAGE);
        assertThat(bad.out()).isEmpty();
        assertThat(bad.err()).startsWith("rt generate: not a number: For input string: \"x\"\n").contains("usage: rt generate KIND ARGS...");
        assertThat(rt("generate").rc()).isEqualTo(ExitCode.USAGE);
        assertThat(rt("generate", "teapot", "3").err()).startsWith("rt generate: unknown scene kind 'teapot'");
        assertThat(rt("generate", "obj", "--turn", "5", "m.obj").err()).startsWith("rt generate: --keep-units, --aspect and --turn shape a staged scene");
    }

    @Test
    void stageIsObjStage() throws IOException {
        Path obj = knot(800);
        Run staged = rt("stage", obj.toString());
        assertThat(staged.rc()).as(staged.err()).isZero();
        assertThat(staged.err()).isEmpty();
        assertThat(staged.out()).isEqualTo(oldEntry("obj", "--stage", obj.toString()).out());
        ReadResult r = SceneReader.read(staged.out());
        assertThat(r.diagnostics()).isEmpty();
        assertThat(r.scene().lights()).hasSize(2);

        String[] options = {"--up", "-z", "--turn", "-30", "--aspect", "1:1", "--keep-units"};
        Run shaped = rt("stage", options[0], options[1], options[2], options[3], options[4], options[5], options[6], obj.toString());
        assertThat(shaped.rc()).as(shaped.err()).isZero();
        assertThat(shaped.out()).isEqualTo(oldEntry("obj", "--stage", options[0], options[1], options[2], options[3], options[4], options[5],
                options[6], obj.toString()).out());
        assertThat(rt("stage", "--up=-z", "--turn=-30", "--aspect=1:1", "--keep-units", obj.toString()).out()).isEqualTo(shaped.out());
    }

    @Test
    void stageSaysWhatIsWrong() throws IOException {
        Run badAxis = rt("stage", "--up", "w", "m.obj");
        assertThat(badAxis.rc()).isEqualTo(ExitCode.USAGE);
        assertThat(badAxis.err()).isEqualTo("rt stage: --up takes x, y, z, -x, -y or -z, not 'w'\nTry 'rt stage --help' for the options.\n");
        assertThat(rt("stage", "--aspect", "wide", "m.obj").err()).startsWith("rt stage: not a number: ");
        assertThat(rt("stage", "--aspect", "0:1", "m.obj").err()).startsWith("rt stage: --aspect takes W:H, e.g. 16:9, not '0:1'");
        Run none = rt("stage");
        assertThat(none.rc()).isEqualTo(ExitCode.USAGE);
        assertThat(none.err()).contains("FILE.obj").contains("Try 'rt stage --help'");
        Run two = rt("stage", "a.obj", "b.obj");
        assertThat(two.rc()).isEqualTo(ExitCode.USAGE);
        assertThat(rt("stage", "--bogus", "a.obj").rc()).isEqualTo(ExitCode.USAGE);
        Run missing = rt("stage", tmp.resolve("none.obj").toString());
        assertThat(missing.rc()).isEqualTo(ExitCode.IO);
        assertThat(missing.err()).isEqualTo("rt stage: cannot read " + tmp.resolve("none.obj") + ": no such file\n");
        Path flat = Files.writeString(tmp.resolve("flat.obj"), "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n");
        Run unstageable = rt("stage", flat.toString());
        assertThat(unstageable.rc()).isEqualTo(1);
        assertThat(unstageable.err()).startsWith("rt stage: " + flat + ": ");
    }

    @Test
    void eachCommandHasItsHelpAndIsListedInRtsHelp() {
        Run help = rt("--help");
        assertThat(help.rc()).isZero();
        assertThat(help.out()).contains("  compare ").contains("  generate ").contains("  stage ");
        Run generate = rt("generate", "--help");
        assertThat(generate.rc()).isZero();
        assertThat(generate.out()).startsWith("Writes a synthetic scene").contains("Usage: rt generate").contains("knot N")
                .contains("--keep-units").contains("Exit status:");
        Run stage = rt("stage", "--help");
        assertThat(stage.rc()).isZero();
        assertThat(stage.out()).contains("Usage: rt stage").contains("--up=AXIS").contains("--turn=DEG").contains("--aspect=W:H")
                .contains("--keep-units");
        assertThat(rt("generate", "obj", "-h").out()).isEqualTo(generate.out());
    }

    @Test
    void aCommandNameAfterOtherArgumentsIsAUsageError() {
        Run late = rt("--size", "8x8", "stage", "m.obj");
        assertThat(late.rc()).isEqualTo(ExitCode.USAGE);
        assertThat(late.err()).isEqualTo("rt: 'stage' must come first: rt stage [options] ...\n");
        assertThat(rt("scene.rts", "generate").err()).startsWith("rt: 'generate' must come first");
    }

    @Test
    void theVersionNamesTheCommitOrSaysWhyNot() {
        assertThat(Main.Version.describe("1.2.0", "0123456789ab", "")).isEqualTo("rt 1.2.0 (commit 0123456789ab)");
        assertThat(Main.Version.describe("1.2.0", "0123456789ab", "yes")).isEqualTo("rt 1.2.0 (commit 0123456789ab, with uncommitted changes)");
        assertThat(Main.Version.describe("1.2.0", "${rt.commit}", "${rt.dirty}")).isEqualTo("rt 1.2.0 (built outside a git checkout: commit unknown)");
        // the build wrote build.properties from the pom and git: the version is the pom's, a commit or the reason there is none
        Run v = rt("--version");
        assertThat(v.rc()).isZero();
        assertThat(v.out()).matches("rt \\d+\\.\\d+\\.\\d+\\S* \\((commit [0-9a-f]{7,40}(, with uncommitted changes)?|built outside a git checkout: commit unknown)\\)\n");
        assertThat(rt("stage", "--version").out()).isEqualTo(v.out());
    }

    private Path knot(int triangles) throws IOException {
        Run knot = rt("generate", "knot", Integer.toString(triangles));
        assertThat(knot.rc()).isZero();
        return Files.writeString(tmp.resolve("knot.obj"), knot.out());
    }
}
