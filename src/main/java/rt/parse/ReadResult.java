package rt.parse;

import java.util.List;
import rt.scene.Scene;

/**
 * What reading an input gives: the scene (always, however bad the input), the messages, the
 * number of lines read and where those lines came from.
 */
public record ReadResult(Scene scene, List<Diagnostic> diagnostics, int lines, SourceMap sources) {
    public ReadResult {
        diagnostics = List.copyOf(diagnostics);
    }

    /** A result read from standard input (or one unnamed stream). */
    public ReadResult(Scene scene, List<Diagnostic> diagnostics, int lines) {
        this(scene, diagnostics, lines, SourceMap.standardInput());
    }

    public boolean hasErrors() {
        return diagnostics.stream().anyMatch(d -> d.severity() == Diagnostic.Severity.ERROR);
    }
}
