package rt.cli;

import java.io.PrintStream;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import rt.tools.Generate;

/** {@code rt stage FILE.obj}: the door into {@link rt.tools.Generate#stage}, which is {@code rt generate obj --stage}. */
@Command(name = "stage", mixinStandardHelpOptions = true, versionProvider = Main.Version.class, sortOptions = false,
        header = "Writes a complete scene round an OBJ model, ready to render",
        description = {"Writes a complete RTS scene round an OBJ model to standard output, ready to render: the model"
                + " scaled by a power of ten so that the seed's 4-decimal numbers keep its detail and set on the origin,"
                + " a camera framing it from a three-quarter view above, a key and a fill light, a mildly reflective"
                + " ground under it, shadows and one mirror bounce on, the materials of its .mtl files"
                + " (docs/staging.md has the rules).", ""},
        exitCodeListHeading = "%nExit status:%n",
        exitCodeList = {"0:scene written (warnings about the model, if any, were printed)",
            "1:the model cannot be staged (no face with an area)", "2:bad command line",
            "3:FILE.obj unreadable, or standard output unwritable", "4:internal error"},
        footer = {"", "Messages about the model go to standard error as FILE:LINE: warning: text",
            "", "Examples:", "  rt generate knot 20000 > knot.obj", "  rt stage knot.obj | rt > knot.png",
            "  rt stage --up z --turn 90 --aspect 1:1 model.obj > model.rts"})
final class StageCommand implements Callable<Integer> {
    @Parameters(index = "0", paramLabel = "FILE.obj", description = "the OBJ model (v, vn, f; its mtllib files are read from beside it)")
    private Path file;

    @Option(names = "--up", paramLabel = "AXIS", completionCandidates = Axes.class,
            description = "the model's up axis: y (default), z, x, -y, -z or -x")
    private String up;

    @Option(names = "--turn", paramLabel = "DEG", description = "walk the camera this many degrees round the model"
            + " (counter-clockwise seen from above), the lights with it (default: 0)")
    private String turn;

    @Option(names = "--aspect", paramLabel = "W:H", description = "the widest picture the camera frames for"
            + " (default: 16:9; every narrower one fits too)")
    private String aspect;

    @Option(names = "--keep-units", description = "keep the model's units and place (its numbers may then need more"
            + " decimals than the seed's format has; rt reads them)")
    private boolean keepUnits;

    private final PrintStream out, err;

    StageCommand(PrintStream out, PrintStream err) {
        this.out = out;
        this.err = err;
    }

    @Override
    public Integer call() {
        try {
            return Generate.stage(file.toString(), up, aspect, turn, keepUnits, out, err, "rt stage");
        } catch (IllegalArgumentException e) { // a bad option value: a usage error, as picocli reports its own
            err.println("rt stage: " + e.getMessage());
            err.println("Try 'rt stage --help' for the options.");
            return ExitCode.USAGE;
        }
    }

    /** The up axes, for the completion. */
    static final class Axes implements Iterable<String> {
        @Override
        public java.util.Iterator<String> iterator() { return List.of("y", "z", "x", "-y", "-z", "-x").iterator(); }
    }
}
