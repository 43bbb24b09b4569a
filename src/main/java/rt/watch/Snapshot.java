package rt.watch;

import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.security.MessageDigest;
import java.security.NoSuchAlgorithmException;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Optional;

/**
 * The contents of a set of files read at one moment, each with its {@link Fingerprint} taken
 * just before it was read (so a watcher comparing later fingerprints with these sees any save
 * that came during or after the reading). Read whole, in one go: a reader parsing a file
 * while an editor rewrites it would see a mixture; a snapshot taken between two fingerprints
 * that agree does not.
 *
 * <p>Also the window's copy of standard input ({@link #of}), which has no file to follow.
 */
public final class Snapshot {
    /** A file that keeps changing while it is read is read at most this often before its last reading is kept. */
    private static final int READ_ATTEMPTS = 3;

    private final List<Path> files;      // empty for standard input
    private final List<String> names;
    private final List<byte[]> contents;
    private final Digest digest;
    // where line() last stopped: part, line number and the offset where that line begins
    private int cursorPart = -1, cursorLine, cursorOffset;

    /**
     * What a snapshot's content was, without the content: each part's name and SHA-256, and
     * the files' fingerprints. What a watcher keeps between saves, so that a big file's bytes
     * are not held for the life of the window.
     */
    public static final class Digest {
        private final List<String> names;
        private final List<byte[]> sums;
        private final List<Fingerprint> fingerprints;

        private Digest(List<String> names, List<byte[]> sums, List<Fingerprint> fingerprints) {
            this.names = names;
            this.sums = sums;
            this.fingerprints = fingerprints;
        }

        List<Fingerprint> fingerprints() { return fingerprints; }

        /** True when every part holds the same bytes as in {@code other}. */
        public boolean sameContent(Digest other) {
            if (other == null || other.sums.size() != sums.size()) return false;
            for (int i = 0; i < sums.size(); i++) if (!Arrays.equals(sums.get(i), other.sums.get(i))) return false;
            return true;
        }

        /** The names of the parts whose bytes differ from {@code earlier}'s (all of them when it is null or of other files). */
        public List<String> changedSince(Digest earlier) {
            if (earlier == null || !earlier.names.equals(names)) return names;
            List<String> changed = new ArrayList<>();
            for (int i = 0; i < names.size(); i++) {
                if (!Arrays.equals(sums.get(i), earlier.sums.get(i)) && !changed.contains(names.get(i))) changed.add(names.get(i));
            }
            return changed;
        }
    }

    private Snapshot(List<Path> files, List<String> names, List<byte[]> contents, List<Fingerprint> fingerprints) {
        this.files = List.copyOf(files);
        this.names = List.copyOf(names);
        this.contents = List.copyOf(contents);
        List<byte[]> sums = new ArrayList<>();
        for (byte[] c : contents) sums.add(sha256(c));
        this.digest = new Digest(this.names, List.copyOf(sums), List.copyOf(fingerprints));
    }

    /** Reads the files in order, each named in messages as it is written in {@code files}. */
    public static Snapshot read(List<Path> files) throws IOException {
        List<String> names = new ArrayList<>();
        List<byte[]> contents = new ArrayList<>();
        List<Fingerprint> prints = new ArrayList<>();
        for (Path f : files) {
            Fingerprint before = Fingerprint.of(f);
            byte[] bytes = readAll(f);
            for (int attempt = 1; attempt < READ_ATTEMPTS && !Fingerprint.of(f).equals(before); attempt++) {
                before = Fingerprint.of(f); // written to while read: once more
                bytes = readAll(f);
            }
            names.add(f.toString());
            contents.add(bytes);
            prints.add(before);
        }
        return new Snapshot(files, names, contents, prints);
    }

    /**
     * One stream's bytes under a name (standard input, which the window reads once and cannot
     * follow); the array is the snapshot's from now on.
     */
    public static Snapshot of(String name, byte[] content) {
        return new Snapshot(List.of(), List.of(name), List.of(content), List.of());
    }

    /** The files read, in order; empty when this is not a reading of files. */
    public List<Path> files() { return files; }

    /** The parts' names, in order, as messages name them. */
    public List<String> names() { return names; }

    /** A fresh stream over each part's bytes, in order. */
    public List<InputStream> streams() {
        List<InputStream> s = new ArrayList<>();
        for (byte[] c : contents) s.add(new ByteArrayInputStream(c));
        return s;
    }

    /** Its content's digest, and the files' fingerprints taken before reading them. */
    public Digest digest() { return digest; }

    /**
     * The text of line {@code number} (1 = first) of the part named {@code name}, without its
     * line end, decoded as UTF-8; empty when there is no such part or line. Asked in rising
     * order of lines, as the reader's messages come, the lines are found in one pass over the
     * part, however many are asked for.
     */
    public synchronized Optional<String> line(String name, int number) {
        int part = names.indexOf(name);
        if (part < 0 || number < 1) return Optional.empty();
        byte[] c = contents.get(part);
        if (part != cursorPart || number < cursorLine) {
            cursorPart = part;
            cursorLine = 1;
            cursorOffset = 0;
        }
        int start = cursorOffset;
        for (int n = cursorLine; n < number; n++) {
            while (start < c.length && c[start] != '\n') start++;
            if (start >= c.length) return Optional.empty();
            start++;
            cursorLine = n + 1;
            cursorOffset = start;
        }
        if (start >= c.length) return Optional.empty();
        int end = start;
        while (end < c.length && c[end] != '\n') end++;
        if (end > start && c[end - 1] == '\r') end--;
        return Optional.of(new String(c, start, end - start, StandardCharsets.UTF_8));
    }

    private static byte[] readAll(Path f) throws IOException {
        try {
            return Files.readAllBytes(f);
        } catch (OutOfMemoryError e) { // over 2 GB, or more than the heap holds
            throw new IOException(f + " is too large to read into memory (" + e.getMessage() + ")");
        }
    }

    private static byte[] sha256(byte[] bytes) {
        try {
            return MessageDigest.getInstance("SHA-256").digest(bytes);
        } catch (NoSuchAlgorithmException e) {
            throw new IllegalStateException("every Java platform has SHA-256", e);
        }
    }
}
