package rt.window;

import java.io.IOException;
import java.nio.file.NoSuchFileException;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import rt.parse.Diagnostic;
import rt.parse.ReadResult;
import rt.parse.SceneReader;
import rt.parse.SourceInput;
import rt.parse.SourceMap;
import rt.scene.Scene;
import rt.watch.Snapshot;

/**
 * One reading of the window's input: the scene and the reader's messages, each with the text
 * of its line; or, when a file could not be read, no scene and that one message. Decides
 * whether a save is shown ({@link #reasonNotShown}).
 *
 * @param scene null when the input could not be read, or once the scene has been compiled ({@link #withoutScene})
 * @param sources how messages name the input's lines (for explanations of pixels); null when unreadable
 */
record Reading(Scene scene, List<Message> messages, int errors, int warnings, boolean readable, boolean hasSurfaces,
        SourceMap sources) {
    Reading {
        messages = List.copyOf(messages);
    }

    /** Parses a snapshot of the input. */
    static Reading of(Snapshot input) {
        try (SourceInput in = SourceInput.of(input.names(), input.streams())) {
            return of(input, SceneReader.read(in));
        } catch (IOException e) {
            throw new IllegalStateException("reading bytes in memory cannot fail", e);
        }
    }

    /** A snapshot as already parsed into {@code result}. */
    static Reading of(Snapshot input, ReadResult result) {
        SourceMap sources = result.sources();
        List<Message> messages = new ArrayList<>();
        int errors = 0;
        for (Diagnostic d : result.diagnostics()) {
            if (d.severity() == Diagnostic.Severity.ERROR) errors++;
            String line = input.line(sources.name(d.line()), sources.localLine(d.line())).orElse("");
            messages.add(new Message(d.severity(), sources.locate(d.line()), d.format(sources), line));
        }
        return new Reading(result.scene(), messages, errors, messages.size() - errors, true, hasSurfaces(result.scene()), sources);
    }

    /** A scene given directly (tests, harnesses): no messages. */
    static Reading of(Scene scene) { return new Reading(scene, List.of(), 0, 0, true, hasSurfaces(scene), SourceMap.standardInput()); }

    /** A file that could not be read. */
    static Reading unreadable(IOException problem) {
        String file = problem instanceof NoSuchFileException n && n.getFile() != null ? n.getFile() : "the scene";
        return failed(file, "cannot read it: " + (problem instanceof NoSuchFileException ? "no such file" : problem.getMessage()));
    }

    /** An input that could not be turned into a scene, for the reason {@code why}, about {@code what} (a file's name). */
    static Reading failed(String what, String why) {
        Message m = new Message(Diagnostic.Severity.ERROR, what, what + ": error: " + why, "");
        return new Reading(null, List.of(m), 1, 0, false, false, null);
    }

    private static boolean hasSurfaces(Scene s) { return !s.root().surfaces().isEmpty() || !s.root().instances().isEmpty(); }

    /**
     * Why this reading is not rendered in place of {@code onScreen}'s, or empty when it is. A
     * save is held back, and the picture of the last shown one stays, when it
     * <ul>
     *   <li>cannot be read (a file removed, as some editors do for a moment while saving);
     *   <li>has more errors than the scene on screen: a mistake just made, or a file caught
     *       half-written (an unclosed model, a reference to a vertex not yet written). Errors
     *       the scene on screen had too do not hold a save back, so an error left alone does
     *       not freeze the window;
     *   <li>has no surfaces while the scene on screen had some: a file emptied or truncated
     *       (an editor's first step of a save), or everything commented out by mistake.
     * </ul>
     * Warnings never hold a save back: the scene renders, as a PNG would, and they are listed;
     * except with {@code strict} ({@code --strict}), where any message does.
     */
    Optional<String> reasonNotShown(Reading onScreen, boolean strict) {
        if (!readable) return Optional.of("it cannot be read");
        if (strict && !messages.isEmpty()) return Optional.of("it has " + counts() + " (--strict)");
        if (errors > onScreen.errors) {
            return Optional.of("it has " + count(errors, "error") + " (the picture had " + (onScreen.errors == 0 ? "none" : onScreen.errors) + ")");
        }
        if (!hasSurfaces && onScreen.hasSurfaces) return Optional.of("it has no surfaces (the picture had some)");
        return Optional.empty();
    }

    /** The same reading without its scene: what the window keeps once the scene is compiled. */
    Reading withoutScene() { return new Reading(null, messages, errors, warnings, readable, hasSurfaces, sources); }

    /** "1 error, 2 warnings", "" when there are none. */
    String counts() {
        if (errors == 0 && warnings == 0) return "";
        if (errors == 0) return count(warnings, "warning");
        if (warnings == 0) return count(errors, "error");
        return count(errors, "error") + ", " + count(warnings, "warning");
    }

    static String count(int n, String what) { return n + " " + what + (n == 1 ? "" : "s"); }
}
