package rt.cli;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import rt.render.Mode;
import rt.render.RenderOptions;

/** The choice of compiler for short renders: taken where the jar's manifest opens the way, and changing no byte. */
class CompilerChoiceTest {
    /** A -XX:+PrintCompilation line of a compile at level 4 (C2) of a method of rt's per-ray code: time, id, flags, level, name. */
    static final String C2_COMPILED_RT = "(?m)^\\s*\\d+\\s+\\d+\\s+[%sbn! ]*4\\s+rt\\.(render\\.|accel\\.Intersector)";

    @TempDir Path tmp;

    @Test
    void estimatesAPrimaryRayPerSampleAndAShadowRayPerLight() {
        RenderOptions o = new RenderOptions(512, 256, 4, Mode.REFERENCE, 2);
        assertThat(CompilerChoice.estimatedRays(o, 0)).isCloseTo(512.0 * 256 * 4, within(0.0));
        assertThat(CompilerChoice.estimatedRays(o, 6)).isCloseTo(512.0 * 256 * 4 * 7, within(0.0));
        assertThat(CompilerChoice.estimatedRays(new RenderOptions(512, 512, 1, Mode.REFERENCE, 2), 6))
                .as("a course scene at its own size is a short render").isLessThan(CompilerChoice.C1_RAY_LIMIT);
        assertThat(CompilerChoice.estimatedRays(new RenderOptions(2048, 2048, 1, Mode.REFERENCE, 2), 6))
                .as("the same at 2048² is not").isGreaterThan(CompilerChoice.C1_RAY_LIMIT);
        assertThat(CompilerChoice.estimatedRays(new RenderOptions(512, 512, 16, Mode.REFERENCE, 2).withAdaptive(2), 6))
                .as("an adaptive render is counted by the samples it typically casts, not its budget")
                .isCloseTo(512.0 * 512 * CompilerChoice.ADAPTIVE_SAMPLES * 7, within(0.0));
    }

    @Test
    void manyPlanesMakeAShortRenderALongOne() {
        double rays = CompilerChoice.estimatedRays(new RenderOptions(512, 512, 1, Mode.REFERENCE, 2), 1);
        assertThat(CompilerChoice.estimatedWork(rays, 0)).isCloseTo(rays, within(0.0));
        assertThat(CompilerChoice.estimatedWork(rays, 2)).as("a course scene's plane or two").isLessThan(CompilerChoice.C1_RAY_LIMIT);
        assertThat(CompilerChoice.estimatedWork(rays, 256)).as("every ray tests all 256").isGreaterThan(CompilerChoice.C1_RAY_LIMIT);
    }

    /** How the JVM of {@link #run} is started. */
    enum Jvm {
        /** as {@code java -jar rt.jar} starts it: the command reached through sun.misc.Unsafe */
        PLAIN,
        /** with the package opened, as a launcher can give it: the command reached through the JDK's factory */
        OPENED,
        /** refusing any directive beyond its default one: the JVM's default compilers */
        REFUSING
    }

    /** rt in a JVM of its own, started as {@code jvm} says; returns its standard output. */
    static String run(Jvm jvm, Path scene, Path out) throws Exception {
        List<String> cmd = new ArrayList<>(List.of(Path.of(System.getProperty("java.home"), "bin", "java").toString(),
                "-Djava.awt.headless=true", "-XX:+PrintCompilation"));
        Files.createDirectories(out.resolveSibling("tmp"));
        cmd.add("-Djava.io.tmpdir=" + out.resolveSibling("tmp")); // where the directive file goes
        if (jvm == Jvm.OPENED) cmd.add("--add-opens=jdk.management/com.sun.management.internal=ALL-UNNAMED");
        if (jvm == Jvm.REFUSING) cmd.addAll(List.of("-XX:+UnlockDiagnosticVMOptions", "-XX:CompilerDirectivesLimit=1"));
        cmd.addAll(List.of("-cp", System.getProperty("java.class.path"), "rt.cli.Main", "-o", out.toString(), scene.toString()));
        Process p = new ProcessBuilder(cmd).redirectError(ProcessBuilder.Redirect.DISCARD).start();
        String said = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
        assertThat(p.waitFor(120, TimeUnit.SECONDS)).isTrue();
        assertThat(p.exitValue()).isZero();
        return said;
    }

    @Test
    void aShortRenderKeepsRtToC1AndWritesTheSameBytesAsC2() throws Exception {
        Path scene = Path.of("scenes/course/3s.rts");
        Path c1 = tmp.resolve("c1.png"), opened = tmp.resolve("opened.png"), c2 = tmp.resolve("c2.png");
        String c1Log = run(Jvm.PLAIN, scene, c1);
        String openedLog = run(Jvm.OPENED, scene, opened);
        String c2Log = run(Jvm.REFUSING, scene, c2);
        for (String log : List.of(c1Log, openedLog)) {
            assertThat(log).as("the directive took: C2 declined rt's methods").contains("excluded by CompileCommand")
                    .as("and C2 compiled none of rt's per-ray code").doesNotContainPattern(C2_COMPILED_RT);
        }
        assertThat(c2Log).as("a JVM that refuses the directive keeps its default").doesNotContain("excluded by CompileCommand")
                .as("and C2 (level 4) compiled rt's per-ray code").containsPattern(C2_COMPILED_RT);
        assertThat(Files.readAllBytes(c1)).as("C1 and C2 compute the same image").isEqualTo(Files.readAllBytes(c2))
                .isEqualTo(Files.readAllBytes(opened));
        try (var left = Files.list(tmp.resolve("tmp"))) {
            assertThat(left).as("the directive files are gone").isEmpty();
        }
    }

    @Test
    void onlyAProcessStartedAsRtIsSteered() throws Exception {
        // this JVM runs rt through Main.run, as a host would: its compilers are left alone
        Path out = tmp.resolve("in-process.png");
        assertThat(Main.run(new String[] {"--size", "16x16", "-o", out.toString(), "scenes/course/3s.rts"}, System.err)).isZero();
        String answer = DiagnosticCommand.execute("Compiler.directives_print");
        assertThat(answer).as("the command is reachable from here").isNotNull();
        assertThat(answer).as("and no directive of rt's was added").doesNotContain("rt/render");
    }
}
