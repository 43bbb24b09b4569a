package rt.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.lang.reflect.Field;
import org.junit.jupiter.api.Test;
import picocli.CommandLine;

/** The hand-parsed command lines mean exactly what picocli makes of them; everything else goes to picocli. */
class FastPathTest {
    static final PrintStream ERR = new PrintStream(new ByteArrayOutputStream());

    static Object[] fields(Main m) throws ReflectiveOperationException {
        String[] names = {"files", "output", "outputDir", "size", "threads", "samples", "adaptive", "threshold", "precise", "strict", "stats"};
        Object[] out = new Object[names.length];
        for (int i = 0; i < names.length; i++) {
            Field f = Main.class.getDeclaredField(names[i]);
            f.setAccessible(true);
            Object v = f.get(m);
            out[i] = v;
        }
        return out;
    }

    @Test
    void ordinaryCommandLinesParseAsPicocliParsesThem() throws ReflectiveOperationException {
        String[][] lines = {{}, {"--stats"}, {"--size", "2048x1024", "-o", "out.png"}, {"--size=64x32", "--threads=3"},
            {"--precise", "--strict", "--spp", "4", "a.rts", "b.rts"}, {"--threads", "1", "scene.rts", "--stats"},
            {"--adaptive", "--spp", "64", "--threshold", "4"}, {"--adaptive", "--threshold=0.5"},
            {"--output-dir", "renders", "a.rts", "b.rts"}, {"--output-dir=out", "--precise", "c.rts"}};
        for (String[] args : lines) {
            Main fast = Main.FastPath.parse(args, ERR);
            assertThat(fast).as(String.join(" ", args)).isNotNull();
            Main slow = new Main(ERR);
            new CommandLine(slow).parseArgs(args);
            assertThat(fields(fast)).as(String.join(" ", args)).isEqualTo(fields(slow));
        }
    }

    @Test
    void picocliParsesSizesToo() {
        // --size went through picocli before the fast path existed: it must keep working there
        Main m = new Main(ERR);
        new CommandLine(m).parseArgs("--size", "64x32", "--");
        Main fast = Main.FastPath.parse(new String[] {"--size", "64x32"}, ERR);
        assertThat(fast.size).isEqualTo(m.size).isEqualTo(new Main.Size(64, 32));
    }

    @Test
    void anythingElseIsLeftToPicocli() {
        String[][] lines = {{"--help"}, {"-h"}, {"--version"}, {"--bogus"}, {"--size"}, {"--size", "12"}, {"--threads", "x"},
            {"--stats=yes"}, {"--"}, {"-"}, {"-o"}, {"--window"}, {"--output-dir"}, {"compare", "a.png", "b.png"}, {"--size", "8x8", "compare", "a", "b"},
            {"generate", "sphere", "10"}, {"stage", "m.obj"}, {"scene.rts", "stage"}, {"--precise", "generate"}};
        for (String[] args : lines) assertThat(Main.FastPath.parse(args, ERR)).as(String.join(" ", args)).isNull();
    }
}
