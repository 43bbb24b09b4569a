package rt.parse;

import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.io.UncheckedIOException;

/** The reader's two forms for tests in other packages: chunked (any chunk size and thread count) and line by line. */
public final class ReaderAccess {
    private ReaderAccess() {}

    /** The chunked reader with chunks of about {@code chunkSize} bytes on {@code threads} threads. */
    public static ReadResult chunked(byte[] input, int chunkSize, int threads) {
        try {
            return SceneReader.read(new ByteArrayInputStream(input), chunkSize, threads, ChunkReader.NO_PROGRESS);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /** The line-by-line reader, the reference. */
    public static ReadResult sequential(byte[] input) {
        try {
            return SceneReader.readSequential(new ByteArrayInputStream(input));
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }
}
