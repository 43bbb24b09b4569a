package rt.parse;

import java.util.List;
import rt.scene.Scene;

/** What reading an input gives: the scene (always, however bad the input) and the messages. */
public record ReadResult(Scene scene, List<Diagnostic> diagnostics, int lines) {
    public ReadResult {
        diagnostics = List.copyOf(diagnostics);
    }

    public boolean hasErrors() {
        return diagnostics.stream().anyMatch(d -> d.severity() == Diagnostic.Severity.ERROR);
    }
}
