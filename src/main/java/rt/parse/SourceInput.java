package rt.parse;

import java.io.FileInputStream;
import java.io.FileNotFoundException;
import java.io.IOException;
import java.io.InputStream;
import java.nio.file.FileSystems;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

/**
 * Several named inputs read as one stream, recording at which line of the whole each begins
 * ({@link #map()}). A part that does not end with a line end gets one, so that the last line
 * of one file never runs into the first line of the next (RTS-SPEC leaves this open;
 * docs/rts-format.md records the decision). Empty parts hold no line and are not recorded.
 */
public final class SourceInput extends InputStream {
    private final List<String> names;
    private final List<InputStream> parts;
    private int current;

    private String[] recordedNames = new String[4];
    private int[] firstLines = new int[4];
    private int recorded;
    private boolean startedCurrent; // a byte of the current part has been delivered
    private int lastByte = '\n';
    private int newlines;           // line ends delivered so far
    private long bytes;             // bytes delivered so far

    private SourceInput(List<String> names, List<InputStream> parts) {
        this.names = names;
        this.parts = parts;
    }

    /** Standard input, or any one stream, named {@code rts} in messages. */
    public static SourceInput of(InputStream in) {
        return new SourceInput(List.of(SourceMap.STANDARD_INPUT_NAME), List.of(in));
    }

    /**
     * The files, opened now (so that a missing one fails before anything is read), named in
     * messages as they are written in {@code files}.
     */
    public static SourceInput open(List<Path> files) throws IOException {
        List<String> names = new ArrayList<>();
        List<InputStream> streams = new ArrayList<>();
        try {
            for (Path f : files) {
                streams.add(openFile(f));
                names.add(f.toString());
            }
        } catch (IOException e) {
            for (InputStream s : streams) s.close();
            throw e;
        }
        return new SourceInput(names, streams);
    }

    /**
     * {@code Files.newInputStream(f)}, opened as a {@link FileInputStream} where it can be: that
     * class is loaded at every JVM's start, the channel classes behind {@code Files} are some
     * twenty more classes to load. Where it fails, {@code Files} opens it, and so throws the
     * exception (and message) it always did, or opens what the other would not (a folder,
     * whose read then fails as it always did).
     */
    static InputStream openFile(Path f) throws IOException {
        if (f.getFileSystem() == FileSystems.getDefault()) {
            try {
                return new FileInputStream(f.toFile());
            } catch (FileNotFoundException e) {
                // Files says why, as it always did
            }
        }
        return Files.newInputStream(f);
    }

    /** Named parts over given streams (tests, the window's re-reads). */
    public static SourceInput of(List<String> names, List<InputStream> streams) {
        if (names.size() != streams.size()) throw new IllegalArgumentException("one name per stream");
        return new SourceInput(List.copyOf(names), List.copyOf(streams));
    }

    /** Where each line came from; complete once the stream has been read to its end. */
    public SourceMap map() {
        if (names.size() == 1 && names.get(0).equals(SourceMap.STANDARD_INPUT_NAME) && parts.size() == 1) {
            return SourceMap.standardInput();
        }
        if (recorded == 0) { // nothing but empty parts: no line to place, any name will do
            return new SourceMap(new String[] {names.isEmpty() ? SourceMap.STANDARD_INPUT_NAME : names.get(0)}, new int[] {1}, 1);
        }
        return new SourceMap(Arrays.copyOf(recordedNames, recorded), Arrays.copyOf(firstLines, recorded), recorded);
    }

    /** Bytes delivered so far (the line ends put between parts included). */
    public long bytesRead() { return bytes; }

    @Override
    public int read() throws IOException {
        byte[] one = new byte[1];
        int n = read(one, 0, 1);
        return n <= 0 ? -1 : one[0] & 0xff;
    }

    @Override
    public int read(byte[] b, int off, int len) throws IOException {
        if (len == 0) return 0;
        while (current < parts.size()) {
            int n = parts.get(current).read(b, off, len);
            if (n > 0) {
                if (!startedCurrent) record();
                // line ends place the parts that follow: the last part's need no counting
                if (current < parts.size() - 1) for (int i = off; i < off + n; i++) if (b[i] == '\n') newlines++;
                lastByte = b[off + n - 1];
                bytes += n;
                return n;
            }
            // this part has ended: close its last line if it left one open and another part follows
            boolean open = startedCurrent && lastByte != '\n';
            parts.get(current).close();
            current++;
            startedCurrent = false;
            if (open && current < parts.size()) {
                b[off] = '\n';
                newlines++;
                bytes++;
                lastByte = '\n';
                return 1;
            }
        }
        return -1;
    }

    private void record() {
        startedCurrent = true;
        if (recorded == firstLines.length) {
            firstLines = Arrays.copyOf(firstLines, 2 * recorded);
            recordedNames = Arrays.copyOf(recordedNames, 2 * recorded);
        }
        recordedNames[recorded] = names.get(current);
        firstLines[recorded] = newlines + 1;
        recorded++;
    }

    @Override
    public void close() throws IOException {
        IOException first = null;
        for (; current < parts.size(); current++) {
            try {
                parts.get(current).close();
            } catch (IOException e) {
                if (first == null) first = e;
            }
        }
        if (first != null) throw first;
    }
}
