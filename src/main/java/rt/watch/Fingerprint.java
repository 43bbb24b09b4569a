package rt.watch;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.nio.file.attribute.BasicFileAttributes;
import java.nio.file.attribute.FileTime;
import java.util.Objects;

/**
 * What a file looks like from outside without reading it: whether it exists, its size, its
 * modification time and its identity on the disk (device and inode where the file system has
 * them). A save changes at least one of these; a save by rename (write a temporary file, move
 * it over the old one, as many editors and {@code sed -i} do) changes the identity even when
 * size and time happen to match.
 */
record Fingerprint(boolean exists, long size, FileTime modified, Object identity) {
    static final Fingerprint MISSING = new Fingerprint(false, -1, null, null);

    static Fingerprint of(Path file) {
        try {
            BasicFileAttributes a = Files.readAttributes(file, BasicFileAttributes.class); // follows links
            return new Fingerprint(true, a.size(), a.lastModifiedTime(), a.fileKey());
        } catch (NoSuchFileException e) {
            return MISSING;
        } catch (IOException e) {
            // unreadable attributes: a value that differs from any real one, so reading is retried
            return new Fingerprint(false, -2, null, e.getClass().getName() + ": " + Objects.toString(e.getMessage()));
        }
    }
}
