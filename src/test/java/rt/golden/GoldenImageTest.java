package rt.golden;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;
import rt.cli.Main;
import rt.compare.Difference;
import rt.compare.ImageFiles;

/**
 * Renders every {@code scenes/NAME.rts} and {@code scenes/SUB/NAME.rts} through the command
 * line (with the options in the {@code .args} file beside it, if present) and compares it with
 * {@code expected-images/NAME.png} or {@code expected-images/SUB/NAME.png}. {@code scenes/course/}
 * is the course suite, written from the course's scenes; {@link ReferenceConformanceTest}
 * proves its expected images are the course's renders wherever {@code ../shared/reference}
 * exists, and this test checks them everywhere, a fresh clone included.
 * Tolerance: every pixel within 1 level per channel (rendering is deterministic; the level
 * allows for last-bit differences of {@code Math.pow} between JVMs). Expected images are
 * only ever written by {@code scripts/regenerate-expected-images.sh}, never by a test.
 */
class GoldenImageTest {
    static final Path SCENES = Path.of("scenes"), EXPECTED = Path.of("expected-images");

    /** Scene names relative to {@code scenes/}, without {@code .rts}: {@code showcase}, {@code course/1s}, ... */
    static Stream<String> scenes() throws IOException {
        try (Stream<Path> files = Files.walk(SCENES, 2)) {
            return files.filter(p -> p.getFileName().toString().endsWith(".rts"))
                    .map(p -> SCENES.relativize(p).toString().replace('\\', '/'))
                    .map(n -> n.substring(0, n.length() - 4)).sorted().toList().stream();
        }
    }

    @Test
    void theCourseSuiteIsBundled() throws IOException {
        assertThat(scenes().filter(n -> n.startsWith("course/")).map(n -> n.substring(7)))
                .containsExactlyInAnyOrder("1s", "1s-d-s-a-0", "1s-d-s-x-0", "1s-d-x-x-0", "1s-x-x-x-0",
                        "1s-x-x-x-0-no-plane", "3s", "3s-with-checks", "sample");
    }

    static List<String> options(String name) throws IOException {
        Path args = SCENES.resolve(name + ".args");
        List<String> out = new ArrayList<>();
        if (Files.exists(args)) {
            for (String word : Files.readString(args).trim().split("\\s+")) if (!word.isEmpty()) out.add(word);
        }
        return out;
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("scenes")
    void rendersAsExpected(String name, @TempDir Path tmp) throws IOException {
        Path expected = EXPECTED.resolve(name + ".png");
        assertThat(expected).as("expected image for scenes/%s.rts (make it with scripts/regenerate-expected-images.sh)", name)
                .exists();
        Path out = tmp.resolve(name.replace('/', '-') + ".png");
        List<String> args = options(name);
        args.addAll(List.of("-o", out.toString(), SCENES.resolve(name + ".rts").toString()));
        ByteArrayOutputStream err = new ByteArrayOutputStream();
        int status = Main.run(args.toArray(String[]::new), new PrintStream(err, true));
        assertThat(status).as("exit status; stderr:%n%s", err).isZero();
        Difference c = Difference.of(ImageFiles.read(expected), ImageFiles.read(out), 1);
        assertThat(c.largest()).as("%s: %s", name, c).isLessThanOrEqualTo(1);
    }

    @Test
    void theScenesTogetherUseEveryLineType() throws IOException {
        StringBuilder all = new StringBuilder();
        for (String name : scenes().toList()) all.append(Files.readString(SCENES.resolve(name + ".rts")));
        for (String type : List.of("##", "vv", "am", "dm", "sm", "ts", "ss", "ps", "se", "pl", "dl", "cc", "tx", "rx",
                "hx", "ux", "ix", "so", "eo", "io", "rv")) {
            assertThat(all.toString()).as("a scene uses '%s'", type).containsPattern("(?m)^\\s*" + type + "(\\s|$)");
        }
    }
}
