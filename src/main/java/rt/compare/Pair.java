package rt.compare;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.TreeSet;
import java.util.stream.Stream;

/**
 * An expected image and the actual one to compare with it, under one name. In folder mode
 * either side may be missing (null): the pair then fails.
 */
public record Pair(String name, Path expected, Path actual) {
    /**
     * The pairs to compare: two image files make one pair, named by the actual file; two
     * folders make one pair per {@code NAME.png} found in either (not in subfolders), matched
     * by file name and sorted by it.
     *
     * @throws NoSuchFileException when either path does not exist
     * @throws IllegalArgumentException when one is a folder and the other is not
     */
    public static List<Pair> of(Path expected, Path actual) throws IOException {
        for (Path p : List.of(expected, actual)) if (!Files.exists(p)) throw new NoSuchFileException(p.toString());
        boolean expectedDir = Files.isDirectory(expected), actualDir = Files.isDirectory(actual);
        if (expectedDir != actualDir) {
            throw new IllegalArgumentException("EXPECTED and ACTUAL must both be image files or both be folders ("
                    + (expectedDir ? expected : actual) + " is a folder, " + (expectedDir ? actual : expected) + " is not)");
        }
        if (!expectedDir) return List.of(new Pair(stem(actual.getFileName().toString()), expected, actual));
        TreeSet<String> names = new TreeSet<>();
        List<String> inExpected = pngs(expected), inActual = pngs(actual);
        names.addAll(inExpected);
        names.addAll(inActual);
        List<Pair> pairs = new ArrayList<>();
        for (String file : names) {
            pairs.add(new Pair(stem(file), inExpected.contains(file) ? expected.resolve(file) : null,
                    inActual.contains(file) ? actual.resolve(file) : null));
        }
        return pairs;
    }

    private static List<String> pngs(Path dir) throws IOException {
        try (Stream<Path> files = Files.list(dir)) {
            return files.filter(Files::isRegularFile).map(p -> p.getFileName().toString())
                    .filter(n -> n.toLowerCase(Locale.ROOT).endsWith(".png")).sorted().toList();
        }
    }

    /** The file name without its extension. */
    static String stem(String file) {
        int dot = file.lastIndexOf('.');
        return dot > 0 ? file.substring(0, dot) : file;
    }
}
