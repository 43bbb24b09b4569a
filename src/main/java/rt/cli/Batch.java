package rt.cli;

import java.io.IOException;
import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import rt.render.RenderOptions;

/**
 * {@code --output-dir DIR}: every FILE is a scene of its own, rendered in turn by this one
 * process into {@code DIR/NAME.png} (NAME: the file name without {@code .rts}), with the same
 * options. Each scene is read, built and rendered from nothing, exactly as a separate run
 * would (no state survives from one scene to the next but the JVM's compiled code, which
 * changes no result), so each image is the same bytes as {@code rt -o DIR/NAME.png FILE}.
 * Scenes after the first are fast because the JVM has started, loaded rt and compiled its
 * hot loops already.
 */
final class Batch {
    private Batch() {}

    static int run(Main main, RenderOptions options) {
        PrintStream err = main.err();
        Path dir = main.outputDir();
        Map<String, Path> scenes = new LinkedHashMap<>();
        for (Path file : main.files()) {
            Path other = scenes.putIfAbsent(name(file), file);
            if (other != null) {
                err.println("rt: --output-dir: " + other + " and " + file + " would both be written to "
                        + dir.resolve(name(file) + ".png") + "; give scenes of the same name separate runs");
                return ExitCode.USAGE;
            }
        }
        try {
            Files.createDirectories(dir);
        } catch (IOException e) {
            err.println("rt: cannot make the output folder " + dir + ": " + e);
            return ExitCode.IO;
        }
        CompilerChoice.forBatch(options);
        if (scenes.size() > 1) WarmUp.run(options);
        int worst = ExitCode.OK;
        List<String> failed = new ArrayList<>();
        for (Map.Entry<String, Path> scene : scenes.entrySet()) {
            Path file = scene.getValue();
            int status = main.renderReportingErrors(List.of(file), dir.resolve(scene.getKey() + ".png"), options, "rt: " + file + ": ");
            if (status != ExitCode.OK) failed.add(file + " (exit " + status + ")");
            worst = worse(worst, status);
        }
        if (!failed.isEmpty()) {
            err.println("rt: --output-dir: " + (scenes.size() - failed.size()) + " of " + scenes.size() + " images written; not written: "
                    + String.join(", ", failed));
        }
        return worst;
    }

    /**
     * The batch's exit status from two scenes' statuses: the worse one, in the order internal
     * error (4) &gt; input unreadable or output unwritable (3) &gt; rejected by --strict (1) &gt;
     * written (0) — the numeric order of the statuses a scene can end with.
     */
    static int worse(int a, int b) { return Math.max(a, b); }

    /** {@code scenes/1s.rts} → {@code 1s}; a name without {@code .rts} stays as it is. */
    static String name(Path file) {
        String n = file.getFileName().toString();
        return n.endsWith(".rts") && n.length() > 4 ? n.substring(0, n.length() - 4) : n;
    }
}
