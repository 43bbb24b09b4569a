package rt.dist;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.nio.file.attribute.PosixFilePermissions;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.TimeUnit;
import java.util.stream.Stream;
import java.util.zip.ZipEntry;
import java.util.zip.ZipInputStream;
import java.util.zip.ZipOutputStream;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The distribution as a user installs it: target/rt-VERSION.tar.gz unpacked into a temporary
 * folder, bin/rt reached through a symlink on a PATH of its own, run from another folder. It
 * must do what {@code java -jar rt.jar} does, byte for byte on every stream and in its exit
 * status, before and after its class-data archive exists, whatever the cache folder allows;
 * the man page must render and the completion complete (bash, and zsh through bashcompinit).
 * Run by {@code mvn -B -Pdist verify} (failsafe), after the archive is built.
 */
class DistributionIT {
    static final Path ROOT = Path.of("").toAbsolutePath();
    static final Path JAR = Path.of(System.getProperty("rt.dist.jar", "target/rt.jar")).toAbsolutePath();
    static final String JAVA = Path.of(System.getProperty("java.home"), "bin", "java").toString();
    static final Path JDK25 = Path.of("/usr/lib/jvm/temurin-25-jdk-amd64");
    static final Path SCENE = ROOT.resolve("scenes/course/3s-with-checks.rts"), MESSY = ROOT.resolve("scenes/messy.rts");

    @TempDir static Path tmp;
    /** The unpacked rt-VERSION folder, and the symlink to its bin/rt in a folder of links. */
    static Path home, rt;

    record Run(int rc, byte[] out, String err) {
        String text() { return new String(out, StandardCharsets.UTF_8); }
    }

    @BeforeAll
    static void unpack() throws Exception {
        Path archive = Path.of(System.getProperty("rt.dist.archive", "target/rt-1.0.0.tar.gz")).toAbsolutePath();
        assertThat(archive).exists();
        Path into = Files.createDirectories(tmp.resolve("opt"));
        assertThat(run(List.of("tar", "xzf", archive.toString(), "-C", into.toString()), Map.of(), null, ROOT).rc()).isZero();
        try (Stream<Path> s = Files.list(into)) {
            home = s.findFirst().orElseThrow();
        }
        assertThat(home.getFileName().toString()).matches("rt-\\d+\\.\\d+\\.\\d+.*");
        for (String f : List.of("bin/rt", "lib/rt.jar", "share/man/man1/rt.1", "share/bash-completion/completions/rt",
            "share/rt/training.rts", "README.md", "LICENSE")) {
            assertThat(home.resolve(f)).as(f).isRegularFile();
        }
        assertThat(Files.isExecutable(home.resolve("bin/rt"))).isTrue();
        // ~/.local/bin/rt -> ../lib/rt-link -> the real bin/rt: a relative link to a link
        Path bin = Files.createDirectories(tmp.resolve("home/.local/bin"));
        Path lib = Files.createDirectories(tmp.resolve("home/.local/lib"));
        Files.createSymbolicLink(lib.resolve("rt-link"), home.resolve("bin/rt"));
        rt = Files.createSymbolicLink(bin.resolve("rt"), Path.of("../lib/rt-link"));
    }

    /** The environment of a user with rt on the PATH, a home and a cache of their own. */
    static Map<String, String> user(String cache) {
        Map<String, String> env = new HashMap<>();
        env.put("PATH", rt.getParent() + ":" + Path.of(JAVA).getParent() + ":/usr/bin:/bin");
        env.put("HOME", tmp.resolve("home").toString());
        env.put("XDG_CACHE_HOME", tmp.resolve(cache).toString());
        env.put("LANG", "C.UTF-8");
        return env;
    }

    static Run run(List<String> cmd, Map<String, String> env, Object stdin, Path dir) throws IOException, InterruptedException {
        ProcessBuilder pb = new ProcessBuilder(cmd).directory(dir.toFile());
        pb.environment().clear();
        pb.environment().putAll(env);
        if (stdin instanceof Path p) pb.redirectInput(p.toFile());
        Process p = pb.start();
        CompletableFuture<byte[]> out = CompletableFuture.supplyAsync(() -> readAll(p.getInputStream()));
        CompletableFuture<byte[]> err = CompletableFuture.supplyAsync(() -> readAll(p.getErrorStream()));
        try (OutputStream in = p.getOutputStream()) {
            if (stdin instanceof byte[] b) in.write(b);
        }
        assertThat(p.waitFor(300, TimeUnit.SECONDS)).as(String.join(" ", cmd)).isTrue();
        return new Run(p.exitValue(), out.join(), new String(err.join(), StandardCharsets.UTF_8));
    }

    private static byte[] readAll(InputStream in) {
        try {
            return in.readAllBytes();
        } catch (IOException e) {
            throw new java.io.UncheckedIOException(e);
        }
    }

    static List<String> line(String first, String... rest) {
        List<String> l = new ArrayList<>(List.of(first));
        l.addAll(List.of(rest));
        return l;
    }

    /** {@code rt ARGS} through the symlink, as typed in a shell, from a folder of the user's. */
    static Run rt(Map<String, String> env, Object stdin, String... args) throws Exception {
        // a shell finds rt on the PATH (Java would look it up on its own PATH)
        return run(withArgs(args), env, stdin, Files.createDirectories(tmp.resolve("work")));
    }

    private static List<String> withArgs(String... args) {
        List<String> l = line("/bin/sh", "-c", "exec rt \"$@\"", "sh");
        l.addAll(List.of(args));
        return l;
    }

    static Run javaJar(Object stdin, String... args) throws Exception {
        List<String> l = line(JAVA, "-jar", JAR.toString());
        l.addAll(List.of(args));
        return run(l, user("unused-cache"), stdin, Files.createDirectories(tmp.resolve("work")));
    }

    /** Waits until no training run holds a lock in the cache; returns the archives in it. */
    static List<Path> archivesWhenTrained(String cache) throws Exception {
        Path dir = tmp.resolve(cache).resolve("rt");
        for (int i = 0; i < 1200; i++) {
            List<Path> locks, archives;
            try (Stream<Path> s = Files.exists(dir) ? Files.list(dir) : Stream.empty()) {
                List<Path> all = s.toList();
                locks = all.stream().filter(p -> p.toString().endsWith(".lock")).toList();
                archives = all.stream().filter(p -> p.toString().matches(".*/rt-\\d+-\\d+-\\d+\\.(jsa|aot)")).toList();
            }
            if (locks.isEmpty()) return archives;
            Thread.sleep(100);
        }
        throw new AssertionError("the training run did not finish in 2 minutes");
    }

    static void assertSameAsJavaJar(Run launcher, Run jar) {
        assertThat(launcher.err()).isEqualTo(jar.err());
        assertThat(launcher.rc()).isEqualTo(jar.rc());
        assertThat(launcher.out()).isEqualTo(jar.out());
    }

    @Test
    void rendersWhatJavaJarRendersBeforeAndAfterItsArchiveExists() throws Exception {
        Map<String, String> env = user("cache-render");
        Run jar = javaJar(SCENE);
        assertThat(jar.rc()).isZero();
        assertThat(jar.out()).isNotEmpty();
        Run first = rt(env, SCENE);
        assertSameAsJavaJar(first, jar);
        assertThat(archivesWhenTrained("cache-render")).hasSize(1);
        for (int i = 0; i < 2; i++) assertSameAsJavaJar(rt(env, SCENE), jar);
        // a file argument, messages on standard error and their exit status, a usage error, --strict
        assertSameAsJavaJar(rt(env, null, "--size", "96x64", SCENE.toString()), javaJar(null, "--size", "96x64", SCENE.toString()));
        Run messy = rt(env, null, MESSY.toString());
        assertThat(messy.err()).contains("messy.rts:5: error: cc:");
        assertSameAsJavaJar(messy, javaJar(null, MESSY.toString()));
        assertSameAsJavaJar(rt(env, null, "--strict", MESSY.toString()), javaJar(null, "--strict", MESSY.toString()));
        Run usage = rt(env, null, "--bogus");
        assertThat(usage.rc()).isEqualTo(2);
        assertSameAsJavaJar(usage, javaJar(null, "--bogus"));
        Run version = rt(env, null, "--version");
        assertThat(version.text()).startsWith("rt ");
        assertSameAsJavaJar(version, javaJar(null, "--version"));
    }

    @Test
    void generateAndStageWork() throws Exception {
        Map<String, String> env = user("cache-tools");
        Run knot = rt(env, null, "generate", "knot", "3000");
        assertThat(knot.rc()).as(knot.err()).isZero();
        assertThat(knot.text()).startsWith("# a trefoil knot tube").contains("\nv ").contains("\nvn ").contains("\nf ");
        assertSameAsJavaJar(knot, javaJar(null, "generate", "knot", "3000"));
        Path obj = Files.write(tmp.resolve("work/knot.obj"), knot.out());
        Run staged = rt(env, null, "stage", "--turn", "20", "knot.obj");
        assertThat(staged.rc()).as(staged.err()).isZero();
        assertThat(staged.text()).startsWith("## knot.obj staged");
        assertThat(obj.getParent()).isEqualTo(tmp.resolve("work")); // both run there: the same relative name
        assertSameAsJavaJar(staged, javaJar(null, "stage", "--turn", "20", "knot.obj"));
        Run picture = rt(env, staged.out(), "--size", "160x90");
        assertThat(picture.rc()).as(picture.err()).isZero();
        assertThat(picture.out()).startsWith((byte) 0x89, (byte) 'P', (byte) 'N', (byte) 'G');
        Run bad = rt(env, null, "stage", "--up", "w", "knot.obj");
        assertThat(bad.rc()).isEqualTo(2);
        assertThat(bad.err()).startsWith("rt stage: --up takes");
        assertThat(rt(env, null, "generate", "sphere", "x").rc()).isEqualTo(2);
    }

    /** The scene at 128², as a file argument: a quicker render, the same code. */
    static final String[] SMALL = {"--size", "128x128", SCENE.toString()};

    @Test
    void aCacheThatCannotBeWrittenIsNoFailure() throws Exception {
        Run jar = javaJar(null, SMALL);
        // the cache folder under a plain file: no one, root included, can make it
        Path file = Files.writeString(tmp.resolve("a-file"), "not a folder");
        Map<String, String> env = user("unused");
        env.put("XDG_CACHE_HOME", file.resolve("cache").toString());
        assertSameAsJavaJar(rt(env, null, SMALL), jar);
        assertSameAsJavaJar(rt(env, null, SMALL), jar);
        // no XDG_CACHE_HOME, and a home that cannot be written (read-only for a user; under a file for root)
        Path ro = Files.createDirectories(tmp.resolve("ro-home"));
        Files.setPosixFilePermissions(ro, PosixFilePermissions.fromString("r-xr-xr-x"));
        for (Path homeDir : List.of(ro, file.resolve("home"))) {
            env = user("unused");
            env.remove("XDG_CACHE_HOME");
            env.put("HOME", homeDir.toString());
            assertSameAsJavaJar(rt(env, null, SMALL), jar);
        }
        // no HOME at all
        env.remove("HOME");
        assertSameAsJavaJar(rt(env, null, SMALL), jar);
        // RT_CACHE=off: no archive made
        env = user("cache-off");
        env.put("RT_CACHE", "off");
        assertSameAsJavaJar(rt(env, null, SMALL), jar);
        assertThat(tmp.resolve("cache-off")).doesNotExist();
    }

    @Test
    void concurrentFirstRunsMakeOneArchive() throws Exception {
        Map<String, String> env = user("cache-concurrent");
        Run jar = javaJar(null, "--size", "128x128", SCENE.toString());
        List<CompletableFuture<Run>> runs = new ArrayList<>();
        for (int i = 0; i < 4; i++) {
            runs.add(CompletableFuture.supplyAsync(() -> {
                try {
                    return rt(env, null, "--size", "128x128", SCENE.toString());
                } catch (Exception e) {
                    throw new IllegalStateException(e);
                }
            }));
        }
        for (CompletableFuture<Run> r : runs) assertSameAsJavaJar(r.join(), jar);
        List<Path> archives = archivesWhenTrained("cache-concurrent");
        assertThat(archives).hasSize(1);
        try (Stream<Path> s = Files.list(tmp.resolve("cache-concurrent/rt"))) {
            assertThat(s.map(p -> p.getFileName().toString())).allMatch(n -> n.matches("rt-\\d+-\\d+-\\d+\\.(jsa|aot)")); // no temporary left
        }
        assertSameAsJavaJar(rt(env, null, "--size", "128x128", SCENE.toString()), jar);
    }

    /**
     * The launcher passes the archive it made, and only to the JDK and the jar it was made for: a
     * java that logs its arguments stands in for the JDK (its release file copied), and the jar
     * is rebuilt (one more entry: same classes, other bytes).
     */
    /** A JDK folder whose bin/java logs its arguments to {@code log} and runs {@code jdk}'s; its release file copied. */
    static Path standIn(Path jdk, String name, Path log) throws IOException {
        Path bin = Files.createDirectories(tmp.resolve(name + "/bin"));
        Path java = Files.writeString(bin.resolve("java"), "#!/bin/sh\necho \"$*\" >> '" + log + "'\nexec '"
                + jdk.resolve("bin/java") + "' \"$@\"\n");
        Files.setPosixFilePermissions(java, PosixFilePermissions.fromString("rwxr-xr-x"));
        Files.copy(jdk.resolve("release"), bin.getParent().resolve("release"));
        return bin.getParent();
    }

    /**
     * The last command line the stand-in ran, up to its jar, given a render long enough for
     * C2 (800², 4.5·10⁶ rays by CompilerChoice's estimate) under -XX:+PrintCompilation: the
     * per-ray code must reach tier 4. (A training run that left CompilerChoice's directive in
     * the archive kept it to C1 in every later run: 35 % more CPU on long renders.) And a short
     * one, whose per-ray code C1 must compile.
     */
    static void assertArchiveLeavesTheCompilersAlone(Path jdk, Path log) throws Exception {
        List<String> calls = Files.readAllLines(log);
        List<String> words = new ArrayList<>(List.of(calls.get(calls.size() - 1).split(" ")));
        List<String> cmd = new ArrayList<>(List.of(jdk.resolve("bin/java").toString(), "-XX:+PrintCompilation"));
        cmd.addAll(words.subList(0, words.indexOf("-jar") + 2));
        assertThat(String.join(" ", cmd)).containsPattern("-XX:(SharedArchiveFile|AOTCache)=\\S+\\.(jsa|aot)");
        List<String> longRender = new ArrayList<>(cmd), shortRender = new ArrayList<>(cmd);
        longRender.addAll(List.of("--size", "800x800", "-o", "/dev/null", SCENE.toString()));
        Run r = run(longRender, user("unused"), null, tmp);
        assertThat(r.rc()).as(r.err()).isZero();
        assertThat(r.text()).containsPattern("\\s4\\s+rt\\.render\\.Tracer::shade ");
        // a short render: CompilerChoice keeps the per-ray code to C1, which compiles it (tier 1);
        // an archive that left it marked as queued kept it interpreted (JDK 17, 10 times the CPU)
        shortRender.addAll(List.of("--size", "256x256", "-o", "/dev/null", SCENE.toString()));
        r = run(shortRender, user("unused"), null, tmp);
        assertThat(r.rc()).as(r.err()).isZero();
        assertThat(r.text()).containsPattern("\\s1\\s+rt\\.render\\.Tracer::shade ")
                .containsPattern("\\s1\\s+rt\\.accel\\.Intersector::occluded ");
    }

    @Test
    void anArchiveIsUsedOnlyWithItsJdkAndItsJar() throws Exception {
        Path log = tmp.resolve("java-args.log");
        Path fake = standIn(Path.of(System.getProperty("java.home")), "fake-jdk", log);
        Map<String, String> env = user("cache-keys");
        env.put("JAVA_HOME", fake.toString());
        Run jar = javaJar(null, SMALL);

        assertSameAsJavaJar(rt(env, null, SMALL), jar);
        List<Path> made = archivesWhenTrained("cache-keys");
        assertThat(made).hasSize(1);
        String archive = made.get(0).toString();
        assertSameAsJavaJar(rt(env, null, SMALL), jar);
        List<String> calls = Files.readAllLines(log);
        assertThat(calls.get(calls.size() - 1)).contains(archive).endsWith("-jar " + home.resolve("lib/rt.jar") + " " + String.join(" ", SMALL));
        assertArchiveLeavesTheCompilersAlone(Path.of(System.getProperty("java.home")), log);

        // another JDK (the real one, not the stand-in): an archive of its own
        Map<String, String> real = user("cache-keys");
        assertSameAsJavaJar(rt(real, null, SMALL), jar);
        List<Path> two = archivesWhenTrained("cache-keys");
        assertThat(two).hasSize(2).contains(made.get(0));

        // another build of the jar in place: a new archive, never the old one; and the old archive
        // put under the new one's name (as if a stale build had made it) is refused by the JVM
        // without a word on any stream
        Path installed = home.resolve("lib/rt.jar"), saved = tmp.resolve("rt.jar.saved");
        Files.copy(installed, saved);
        try {
            rebuild(saved, installed);
            Files.writeString(log, "");
            assertSameAsJavaJar(rt(env, null, SMALL), jar);
            assertThat(Files.readString(log)).doesNotContain(archive);
            List<Path> three = new ArrayList<>(archivesWhenTrained("cache-keys"));
            three.removeAll(two);
            assertThat(three).hasSize(1);
            Files.copy(Path.of(archive), three.get(0), StandardCopyOption.REPLACE_EXISTING);
            Files.writeString(log, "");
            assertSameAsJavaJar(rt(env, null, SMALL), jar);
            assertThat(Files.readString(log)).contains(three.get(0).toString());
        } finally {
            Files.copy(saved, installed, StandardCopyOption.REPLACE_EXISTING);
        }
    }

    /** {@code to}: the entries of jar {@code from}, and one more. */
    static void rebuild(Path from, Path to) throws IOException {
        try (ZipInputStream in = new ZipInputStream(Files.newInputStream(from));
             ZipOutputStream out = new ZipOutputStream(Files.newOutputStream(to))) {
            for (ZipEntry e; (e = in.getNextEntry()) != null; ) {
                out.putNextEntry(new ZipEntry(e.getName()));
                in.transferTo(out);
                out.closeEntry();
            }
            out.putNextEntry(new ZipEntry("rebuilt.txt"));
            out.write("another build".getBytes(StandardCharsets.US_ASCII));
            out.closeEntry();
        }
    }

    @Test
    void anotherJdkRendersTheSameWithItsOwnArchive() throws Exception {
        org.junit.jupiter.api.Assumptions.assumeTrue(Files.isExecutable(JDK25.resolve("bin/java")), "JDK 25 is not installed");
        Map<String, String> env = user("cache-25");
        Path log = tmp.resolve("java-25-args.log");
        env.put("JAVA_HOME", standIn(JDK25, "jdk-25", log).toString());
        Run jar = javaJar(null, SMALL);
        assertSameAsJavaJar(rt(env, null, SMALL), jar);
        assertThat(archivesWhenTrained("cache-25")).singleElement().matches(p -> p.toString().endsWith(".aot"));
        assertSameAsJavaJar(rt(env, null, SMALL), jar);
        assertThat(Files.readAllLines(log).get(Files.readAllLines(log).size() - 1)).contains("-XX:AOTCache=");
        assertArchiveLeavesTheCompilersAlone(JDK25, log);
        assertSameAsJavaJar(rt(env, null, "--strict", MESSY.toString()), javaJar(null, "--strict", MESSY.toString()));
    }

    @Test
    void withoutJavaItSaysSoAndExits3() throws Exception {
        // a PATH with the tools the launcher uses, and no java
        Path tools = Files.createDirectories(tmp.resolve("no-java-bin"));
        for (String t : List.of("sh", "ls", "cat", "cksum", "mkdir", "nice", "mv", "rm", "find")) {
            Path where = Stream.of("/usr/bin/", "/bin/").map(d -> Path.of(d + t)).filter(Files::isExecutable).findFirst().orElseThrow();
            Files.createSymbolicLink(tools.resolve(t), where);
        }
        Map<String, String> env = user("cache-none");
        env.put("PATH", rt.getParent() + ":" + tools);
        Run none = rt(env, SCENE);
        assertThat(none.rc()).isEqualTo(3);
        assertThat(none.out()).isEmpty();
        assertThat(none.err()).isEqualTo("rt: no Java found: rt needs Java 17 or later; install one, put its bin on the PATH or set JAVA_HOME to it\n");
        env.put("JAVA_HOME", tmp.resolve("nowhere").toString());
        Run wrong = rt(env, SCENE);
        assertThat(wrong.rc()).isEqualTo(3);
        assertThat(wrong.err()).startsWith("rt: JAVA_HOME is " + tmp.resolve("nowhere") + ", but it has no bin/java");
    }

    @Test
    void rtJavaOptsReachTheJvm() throws Exception {
        Map<String, String> env = user("cache-opts");
        env.put("RT_JAVA_OPTS", "-Xmx1m -XX:+UseG1GC");
        Run small = rt(env, null, SMALL);
        assertThat(small.rc()).isNotZero(); // 1 MB of heap: the JVM cannot even start rt
        env.put("RT_JAVA_OPTS", "-XX:+UseSerialGC -Dunused=1");
        assertSameAsJavaJar(rt(env, null, SMALL), javaJar(null, SMALL));
        archivesWhenTrained("cache-opts");
    }

    @Test
    void theManPageRenders() throws Exception {
        Map<String, String> env = user("unused");
        env.put("MANWIDTH", "80");
        Run man = run(List.of("man", "-l", home.resolve("share/man/man1/rt.1").toString()), env, null, tmp);
        assertThat(man.err()).isEmpty();
        assertThat(man.rc()).isZero();
        String page = man.text();
        for (String s : List.of("NAME", "SYNOPSIS", "OPTIONS", "COMMANDS", "INPUT", "MESSAGES", "EXIT STATUS", "ENVIRONMENT", "FILES",
            "EXAMPLES", "rt compare", "rt generate", "rt stage", "--precise", "--explain-format=FORMAT", "--keep-units", "RT_JAVA_OPTS",
            "XDG_CACHE_HOME", "FILE:LINE: warning: text", "rt generate knot 20000 > knot.obj")) {
            assertThat(page).as(s).contains(s);
        }
        assertThat(page).doesNotContain("include::").doesNotContain("{parts}");
    }

    /** Completions bash offers for the words of {@code line} (the last one being completed). */
    static List<String> bashCompletes(String line) throws Exception {
        String script = "source '" + home.resolve("share/bash-completion/completions/rt") + "'\n"
                + "COMP_LINE='" + line + "'; COMP_POINT=${#COMP_LINE}; read -r -a COMP_WORDS <<< \"$COMP_LINE\"\n"
                + "case $COMP_LINE in *' ') COMP_WORDS+=(''); esac; COMP_CWORD=$(( ${#COMP_WORDS[@]} - 1 ))\n"
                + "_complete_rt; printf '%s\\n' \"${COMPREPLY[@]}\"\n";
        Run r = run(List.of("bash", "--norc", "-c", script), user("unused"), null, ROOT);
        // compopt only works inside a completion bash runs itself; called directly it says so, harmlessly
        assertThat(r.err().replace(home.resolve("share/bash-completion/completions/rt") + ": line ", "")
                .replaceAll("\\d+: compopt: not currently executing completion function\n", "")).isEmpty();
        return List.of(r.text().split("\n"));
    }

    @Test
    void bashCompletesOptionsCommandsValuesAndFiles() throws Exception {
        assertThat(bashCompletes("rt --pre")).contains("--precise");
        assertThat(bashCompletes("rt --explain-format ")).contains("text", "json");
        assertThat(bashCompletes("rt st")).contains("stage");
        assertThat(bashCompletes("rt stage --")).contains("--up", "--turn", "--aspect", "--keep-units");
        assertThat(bashCompletes("rt stage --up ")).contains("z", "-z");
        assertThat(bashCompletes("rt generate ")).contains("checkerboard", "knot", "obj");
        assertThat(bashCompletes("rt compare --")).contains("--max", "--report");
        assertThat(bashCompletes("rt scenes/course/3s-w")).contains("scenes/course/3s-with-checks.rts");
    }

    /**
     * zsh loads the bash completion through bashcompinit: an interactive zsh (in zsh's own
     * pseudo-terminal module) is given "rt --pre" and a tab, and the line becomes "rt --precise".
     */
    @Test
    void zshCompletesThroughBashcompinit() throws Exception {
        Path zsh = Stream.of("/usr/bin/zsh", "/bin/zsh").map(Path::of).filter(Files::isExecutable).findFirst()
                .orElseThrow(() -> new AssertionError("zsh is not installed (.ci/run installs it)"));
        Path zdot = Files.createDirectories(tmp.resolve("zdot"));
        Files.writeString(zdot.resolve(".zshrc"), "autoload -U +X compinit && compinit -u\nautoload -U +X bashcompinit && bashcompinit\n"
                + "source '" + home.resolve("share/bash-completion/completions/rt") + "'\nPS1='> '\n");
        String driver = """
                zmodload zsh/zpty
                zpty -b z 'ZDOTDIR=%s %s -i'
                zpty -w -n z $'rt --pre\\t'
                sleep 2
                zpty -w -n z $'\\x01echo \\x27LINE:\\x27\\n'
                sleep 1
                out=
                while zpty -r -t z chunk; do out+=$chunk; done
                print -r -- "$out"
                zpty -d z
                """.formatted(zdot, zsh);
        Run r = run(List.of(zsh.toString(), "-f", "-c", driver), user("unused"), null, tmp);
        assertThat(r.text()).contains("LINE:rt --precise");
    }
}
