package rt.golden;

import static org.assertj.core.api.Assertions.assertThat;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;
import rt.cli.Main;
import rt.compare.Difference;
import rt.compare.ImageFiles;

/**
 * The course's reference folder ({@code ../shared/reference}, beside the project, or
 * {@code -Drt.reference=DIR}; every test here is skipped where it does not exist) against rt and against the bundled course suite:
 * <ul>
 * <li>rt renders every course scene, default options, within the conformance limits of the
 *     course solution's render: the {@code 1s*} and {@code 3s} images within 1 level on every
 *     pixel, the others with at most 0.1 % of pixels more than 1 level off;
 * <li>{@code expected-images/course/NAME.png}, which {@link GoldenImageTest} checks on every
 *     clone, is within the same limits of the course's image: the golden images are the
 *     course's pictures;
 * <li>{@code scenes/course/NAME.rts}, written from the course scene's facts, renders to the
 *     same bytes as the course's own file: it is the same scene.
 * </ul>
 */
class ReferenceConformanceTest {
    /** {@code ../shared/reference}, or the folder named by {@code -Drt.reference=DIR} (e.g. from a worktree elsewhere). */
    static final Path REFERENCE = Path.of(System.getProperty("rt.reference", Path.of("..", "shared", "reference").toString()));
    static final Path COURSE_SCENES = Path.of("scenes", "course"), COURSE_IMAGES = Path.of("expected-images", "course");

    static Stream<String> scenes() throws IOException {
        if (!Files.isDirectory(REFERENCE)) return Stream.of("(no reference folder)");
        try (Stream<Path> files = Files.list(REFERENCE)) {
            return files.map(p -> p.getFileName().toString()).filter(n -> n.endsWith(".rts"))
                    .map(n -> n.substring(0, n.length() - 4))
                    .filter(n -> Files.exists(REFERENCE.resolve(n + ".png"))).sorted().toList().stream();
        }
    }

    static void assumeReference() {
        assumeTrue(Files.isDirectory(REFERENCE), "no ../shared/reference beside the project");
    }

    /** The conformance limits: exact to 1 level on the sphere scenes, 99.9 % of pixels within 1 level elsewhere. */
    static void assertWithinLimits(String name, Difference c) {
        if (name.startsWith("1s") || name.equals("3s")) {
            assertThat(c.largest()).as("%s: %s", name, c).isLessThanOrEqualTo(1);
        } else {
            assertThat(c.percentOver()).as("%s: %s", name, c).isLessThanOrEqualTo(0.1);
        }
    }

    static Path render(Path scene, Path out) {
        ByteArrayOutputStream err = new ByteArrayOutputStream();
        int status = Main.run(new String[] {"-o", out.toString(), scene.toString()}, new PrintStream(err, true));
        assertThat(status).as("exit status for %s; stderr:%n%s", scene, err).isZero();
        assertThat(err.toString()).as("messages for %s", scene).isEmpty();
        return out;
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("scenes")
    void matchesTheCourseRender(String name, @TempDir Path tmp) throws IOException {
        assumeReference();
        Path out = render(REFERENCE.resolve(name + ".rts"), tmp.resolve(name + ".png"));
        assertWithinLimits(name, Difference.of(ImageFiles.read(REFERENCE.resolve(name + ".png")), ImageFiles.read(out), 1));
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("scenes")
    void theBundledExpectedImageIsTheCourseRender(String name) throws IOException {
        assumeReference();
        Path bundled = COURSE_IMAGES.resolve(name + ".png");
        assertThat(bundled).as("the course suite's image of %s", name).exists();
        assertWithinLimits(name, Difference.of(ImageFiles.read(REFERENCE.resolve(name + ".png")), ImageFiles.read(bundled), 1));
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("scenes")
    void theBundledSceneIsTheCourseScene(String name, @TempDir Path tmp) throws IOException {
        assumeReference();
        Path bundled = COURSE_SCENES.resolve(name + ".rts");
        assertThat(bundled).as("the course suite's scene for %s", name).exists();
        byte[] course = Files.readAllBytes(render(REFERENCE.resolve(name + ".rts"), tmp.resolve("course.png")));
        byte[] ours = Files.readAllBytes(render(bundled, tmp.resolve("ours.png")));
        assertThat(ours).as("render of %s, byte for byte the render of the course's %s.rts", bundled, name).isEqualTo(course);
    }

    @Test
    void theBundledSuiteHoldsEveryCourseSceneAndNothingElse() throws IOException {
        assumeReference();
        try (Stream<Path> files = Files.list(COURSE_SCENES)) {
            assertThat(files.map(p -> p.getFileName().toString()).filter(n -> n.endsWith(".rts"))
                    .map(n -> n.substring(0, n.length() - 4))).containsExactlyInAnyOrderElementsOf(scenes().toList());
        }
    }
}
