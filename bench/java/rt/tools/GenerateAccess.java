package rt.tools;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;

/** Lets the benchmarks in other packages generate scenes in memory. */
public final class GenerateAccess {
    private GenerateAccess() {}

    public static void run(String[] args, PrintStream out) {
        if (Generate.run(args, out, new PrintStream(new ByteArrayOutputStream())) != 0) {
            throw new IllegalArgumentException("bad generator arguments");
        }
        out.flush();
    }
}
