package rt.cli;

import java.io.PrintStream;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Parameters;
import rt.tools.Generate;

/**
 * {@code rt generate KIND ARGS...}: the door into {@link rt.tools.Generate}. picocli gives it
 * its place in {@code rt --help}, the man page and the completion; the arguments themselves
 * go to Generate as they were typed (options among them: the command line sets unmatched
 * options to be arguments), which parses them and says what is wrong with them, as the old
 * {@code java -cp rt.jar rt.tools.Generate} entry did.
 */
@Command(name = "generate", mixinStandardHelpOptions = true, versionProvider = Main.Version.class,
        header = "Writes a synthetic scene, an OBJ model to stage, or an OBJ model as RTS",
        description = {"Writes a synthetic RTS scene to standard output, an OBJ model to stage (knot), or an OBJ model"
                + " converted to RTS (obj). The numbers and seeds decide the scene alone: the same arguments write the same bytes.", ""},
        exitCodeListHeading = "%nExit status:%n",
        exitCodeList = {"0:written", "1:obj --stage: the model cannot be staged (no face with an area)",
            "2:bad command line (the usage follows the message)", "3:FILE.obj unreadable, or standard output unwritable",
            "4:internal error"},
        footer = {"", "Messages about an OBJ model go to standard error as FILE:LINE: warning: text"})
final class GenerateCommand implements Callable<Integer> {
    @Parameters(index = "0", arity = "0..1", paramLabel = "KIND", completionCandidates = Kinds.class,
            description = "checkerboard, sphere, spheres, instances, nested, knot or obj (see Kinds)")
    private String kind;

    @Parameters(index = "1..*", paramLabel = "ARG", description = "the kind's numbers, or for obj [OPTIONS] FILE.obj (see Kinds)")
    private List<String> args = new ArrayList<>();

    private final PrintStream out, err;

    GenerateCommand(PrintStream out, PrintStream err) {
        this.out = out;
        this.err = err;
    }

    @Override
    public Integer call() {
        List<String> all = new ArrayList<>(args.size() + 1);
        if (kind != null) all.add(kind);
        all.addAll(args);
        return Generate.run(all.toArray(new String[0]), out, err, "rt generate");
    }

    /** The kinds, for the completion. */
    static final class Kinds implements Iterable<String> {
        @Override
        public java.util.Iterator<String> iterator() { return Generate.KINDS.iterator(); }
    }

    /**
     * The kinds and obj's options as {@code rt generate --help} lists them, after its
     * description: Generate's own usage, less its first line and its example.
     */
    static String[] kindHelp() {
        String[] lines = Generate.USAGE.split("\n");
        java.util.List<String> help = new ArrayList<>();
        help.add("Kinds:");
        for (int i = 1; i < lines.length && !lines[i].equals("example:"); i++) {
            String line = lines[i].equals("obj options:") ? "Options of obj:" : lines[i];
            help.add(line.replace("%", "%%"));
        }
        help.add("");
        return help.toArray(new String[0]);
    }
}
