package rt.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * What a plain run must not do on its way (docs/performance.md, issue 16): each costs 10–30 ms
 * of a run whose floor, the JVM's own start, is about 45 ms. rt is started as a user starts it
 * (its own JVM, no test properties), and the classes it loads are read from -verbose:class.
 */
class StartPathTest {
    @TempDir Path tmp;

    /** The classes a run of rt with {@code args} loads from its main class on, one "[class,load] NAME source: ..." line each. */
    List<String> classesLoaded(String... args) throws Exception {
        List<String> cmd = new ArrayList<>(List.of(Path.of(System.getProperty("java.home"), "bin", "java").toString(),
                "-Djava.awt.headless=true", "-Xlog:class+load=info:stdout", "-cp", System.getProperty("java.class.path"), "rt.cli.Main"));
        cmd.addAll(List.of(args));
        Process p = new ProcessBuilder(cmd).redirectError(ProcessBuilder.Redirect.DISCARD).start();
        String out = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
        assertThat(p.waitFor(120, TimeUnit.SECONDS)).isTrue();
        assertThat(p.exitValue()).as("exit status of rt %s", String.join(" ", args)).isZero();
        List<String> loaded = out.lines().filter(l -> l.contains("[class,load]")).toList();
        int main = 0;
        while (main < loaded.size() && !loaded.get(main).contains(" rt.cli.Main ")) main++;
        return loaded.subList(main, loaded.size());
    }

    static void assertPlainStart(List<String> loaded, String what) {
        assertThat(loaded).as(what).isNotEmpty()
                .as("%s: no lambda or indy string concatenation (their bootstrap spins classes)", what)
                .noneMatch(l -> l.contains("$$Lambda") || l.contains("__JVM_LookupDefineClass__"))
                .as("%s: no picocli", what).noneMatch(l -> l.contains(" picocli."))
                .as("%s: no SecureRandom (Files.createTempFile)", what).noneMatch(l -> l.contains("java.security.SecureRandom "))
                .as("%s: no MBean server, no ManagementFactory", what)
                .noneMatch(l -> l.contains("javax.management.MBeanServer") || l.contains("java.lang.management.ManagementFactory "))
                .as("%s: no NIO channels for reading and writing files", what).noneMatch(l -> l.contains("sun.nio.ch.FileChannelImpl "))
                .as("%s: no thread pool (ProcessHandle)", what).noneMatch(l -> l.contains("java.util.concurrent.ThreadPoolExecutor "));
    }

    @Test
    void aRenderLoadsNothingItDoesNotNeed() throws Exception {
        Path empty = tmp.resolve("empty.rts");
        Files.writeString(empty, "vv 0 0 4 0 0 -1\ncc 0\n");
        Path png = tmp.resolve("out.png");
        List<String> nothing = classesLoaded("-o", png.toString(), empty.toString());
        assertPlainStart(nothing, "the empty scene");
        assertThat(nothing).as("nothing to hit: no tracer, no compiler directive")
                .noneMatch(l -> l.contains("rt.render.Tracer ") || l.contains("rt.cli.DiagnosticCommand "));
        List<String> course = classesLoaded("--size", "64x64", "-o", png.toString(), "scenes/course/3s-with-checks.rts");
        assertPlainStart(course, "3s-with-checks");
        assertThat(course).as("a short render gives the JVM its directive").anyMatch(l -> l.contains("rt.cli.DiagnosticCommand "));
    }

    @Test
    void helpAndVersionDoNotStartPicocli() throws Exception {
        assertPlainStart(classesLoaded("--help"), "--help");
        List<String> version = classesLoaded("--version");
        assertThat(version).as("--version: picocli's interface that Version implements, nothing more")
                .filteredOn(l -> l.contains(" picocli.")).hasSize(1).allMatch(l -> l.contains("picocli.CommandLine$IVersionProvider"));
    }
}
