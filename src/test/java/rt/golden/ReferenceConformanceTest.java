package rt.golden;

import static org.assertj.core.api.Assertions.assertThat;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.stream.Stream;
import javax.imageio.ImageIO;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;
import org.junit.jupiter.api.io.TempDir;
import rt.cli.Main;

/**
 * Renders every scene of the course's reference folder ({@code ../shared/reference}, beside
 * the project; skipped where it does not exist) with default options and compares with the
 * course solution's render: the {@code 1s*} and {@code 3s} images within 1 level on every
 * pixel, the others with at least 99.9 % of pixels within 1 level.
 */
class ReferenceConformanceTest {
    static final Path REFERENCE = Path.of("..", "shared", "reference");

    static Stream<String> scenes() throws IOException {
        if (!Files.isDirectory(REFERENCE)) return Stream.of("(no reference folder)");
        try (Stream<Path> files = Files.list(REFERENCE)) {
            return files.map(p -> p.getFileName().toString()).filter(n -> n.endsWith(".rts"))
                    .map(n -> n.substring(0, n.length() - 4))
                    .filter(n -> Files.exists(REFERENCE.resolve(n + ".png"))).sorted().toList().stream();
        }
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("scenes")
    void matchesTheCourseRender(String name, @TempDir Path tmp) throws IOException {
        assumeTrue(Files.isDirectory(REFERENCE), "no ../shared/reference beside the project");
        Path out = tmp.resolve(name + ".png");
        ByteArrayOutputStream err = new ByteArrayOutputStream();
        int status = Main.run(new String[] {"-o", out.toString(), REFERENCE.resolve(name + ".rts").toString()},
                new PrintStream(err, true));
        assertThat(status).as("exit status; stderr:%n%s", err).isZero();
        ImageCompare c = ImageCompare.of(ImageIO.read(out.toFile()), ImageIO.read(REFERENCE.resolve(name + ".png").toFile()));
        if (name.startsWith("1s") || name.equals("3s")) {
            assertThat(c.largest()).as("%s: %s", name, c).isLessThanOrEqualTo(1);
        } else {
            assertThat(c.percentOver1()).as("%s: %s", name, c).isLessThanOrEqualTo(0.1);
        }
    }
}
