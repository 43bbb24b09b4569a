package rt.parse;

import java.io.IOException;
import java.io.InputStream;
import java.util.ArrayDeque;
import java.util.Arrays;

/**
 * Cuts an input stream into chunks of whole lines and has them parsed ({@link ChunkParser})
 * on all cores while it reads on: a file or a pipe is read ahead, chunk after chunk, while
 * the chunks before are parsed. Each parsed chunk goes to the {@link Sink} in input order,
 * on the calling thread, so that whatever has state (the scene reader's merge) sees the
 * input front to back as a line-by-line reader would.
 *
 * <p>An input that fits in one chunk is parsed on the calling thread, with no thread
 * started. A line longer than {@link LineTokenizer#MAX_LINE} bytes is cut to
 * {@code MAX_LINE + 1} bytes on the way (enough for the reader to see that it is too long and
 * to keep its start), so memory never grows with the length of a line.
 */
final class ChunkReader {
    /**
     * Bytes per chunk: large enough to amortise a hand-over, small enough that a chunk's parsed
     * arrays stay below the collector's large-object size and the few in flight are little memory.
     */
    static final int DEFAULT_CHUNK = 1 << 18;

    /** Takes the parsed chunks, in input order. */
    interface Sink {
        /** The lines of the chunk are lines {@code firstLine, firstLine + 1, …} of the input. */
        void take(ChunkParser chunk, int firstLine);
    }

    /** Told how many bytes have been read so far (a progress bar). */
    interface Progress {
        void read(long bytes);
    }

    static final Progress NO_PROGRESS = new Progress() {
        @Override public void read(long bytes) {}
    };

    private final InputStream in;
    private final int chunkSize, threads;
    private final Progress progress;
    private long bytesRead;

    // the carry-over: the start of a line that the last chunk did not end
    private byte[] carry = new byte[0];
    private int carryLength;
    /** The carried partial line is longer than MAX_LINE: its rest is skipped up to its LF. */
    private boolean skipping;
    private boolean eof;

    ChunkReader(InputStream in, int chunkSize, int threads, Progress progress) {
        this.in = in;
        this.chunkSize = Math.max(1, chunkSize);
        this.threads = Math.max(1, threads);
        this.progress = progress;
    }

    /** Bytes read from the input. */
    long bytesRead() { return bytesRead; }

    /** One chunk of whole lines: its bytes and, once parsed, what they hold. */
    private static final class Chunk implements Runnable {
        byte[] bytes;
        int length;
        final ChunkParser parser = new ChunkParser();
        private boolean done;
        private Throwable failure;

        @Override
        public void run() {
            try {
                parser.parse(bytes, length);
            } catch (Throwable t) {
                failure = t;
            }
            synchronized (this) {
                done = true;
                notifyAll();
            }
        }

        synchronized void await() {
            boolean interrupted = false;
            while (!done) {
                try {
                    wait();
                } catch (InterruptedException e) {
                    interrupted = true;
                }
            }
            if (interrupted) Thread.currentThread().interrupt();
            if (failure instanceof RuntimeException r) throw r;
            if (failure instanceof Error e) throw e;
            if (failure != null) throw new IllegalStateException(failure);
        }

        void reset() {
            done = false;
            failure = null;
        }
    }

    /** Reads the whole input, handing every chunk to {@code sink} in order. */
    void run(Sink sink) throws IOException {
        Chunk first = new Chunk();
        if (!fill(first)) return; // an empty input
        int line = 1;
        if (eof) { // all of it in one chunk: no thread needed
            first.run();
            first.await();
            sink.take(first.parser, line);
            return;
        }
        Workers workers = new Workers(threads);
        try {
            // chunks being parsed, oldest first, and parsed ones ready for reuse
            ArrayDeque<Chunk> inFlight = new ArrayDeque<>(), free = new ArrayDeque<>();
            int most = threads + 2;
            workers.submit(first);
            inFlight.add(first);
            while (true) {
                if (!eof && inFlight.size() < most) {
                    Chunk c = free.isEmpty() ? new Chunk() : free.poll();
                    c.reset();
                    if (fill(c)) {
                        workers.submit(c);
                        inFlight.add(c);
                    } else {
                        free.add(c);
                    }
                    continue;
                }
                Chunk c = inFlight.poll();
                if (c == null) break;
                c.await();
                sink.take(c.parser, line);
                line += c.parser.lines;
                free.add(c);
            }
        } finally {
            workers.stop();
        }
    }

    /**
     * Fills c with the carry-over and then the input up to the last whole line that fits;
     * false when nothing is left. At the end of the input the last line need not end with LF.
     */
    private boolean fill(Chunk c) throws IOException {
        // read up to `want` bytes: the chunk size, more only while one line does not fit
        int want = Math.max(chunkSize, carryLength + 1);
        byte[] b = c.bytes = room(c.bytes, want);
        System.arraycopy(carry, 0, b, 0, carryLength);
        int n = carryLength;
        carryLength = 0;
        while (true) {
            while (n < want && !eof) {
                int r = in.read(b, n, want - n);
                if (r < 0) {
                    eof = true;
                } else {
                    bytesRead += r;
                    n += skipping ? skip(b, n, r) : r;
                }
            }
            if (eof || lastLineEnd(b, n) >= 0) break;
            // no line end in `want` bytes: one line longer than that
            if (want <= LineTokenizer.MAX_LINE + 1) {
                want = Math.min(2 * want, LineTokenizer.MAX_LINE + 2);
            } else {
                // keep MAX_LINE + 1 bytes of it, skip the rest up to its LF (read in pieces of 64 KiB)
                n = LineTokenizer.MAX_LINE + 1;
                want = n + (1 << 16);
                skipping = true;
            }
            b = c.bytes = room(b, want);
        }
        progress.read(bytesRead);
        int end = n;
        if (!eof) {
            end = lastLineEnd(b, n) + 1;
            int rest = n - end;
            if (carry.length < rest) carry = new byte[Math.max(rest, Math.min(2 * carry.length + 16, chunkSize))];
            System.arraycopy(b, end, carry, 0, rest);
            carryLength = rest;
        }
        c.length = end;
        return end > 0;
    }

    /** b, or a copy of it with room for {@code want} bytes (grown at least twofold, up to what the longest line needs). */
    private static byte[] room(byte[] b, int want) {
        if (b != null && b.length >= want) return b;
        int most = LineTokenizer.MAX_LINE + 2 + (1 << 16);
        int size = b == null ? want : Math.max(want, Math.min(2 * b.length, most));
        return b == null ? new byte[size] : Arrays.copyOf(b, size);
    }

    /** The index of the last LF in b[0, n), or −1. */
    private static int lastLineEnd(byte[] b, int n) {
        for (int i = n - 1; i >= 0; i--) if (b[i] == '\n') return i;
        return -1;
    }

    /**
     * While skipping the rest of an overlong line: drops b[at, at + r) up to its first LF (kept,
     * with what follows, moved to at); returns how many bytes are kept.
     */
    private int skip(byte[] b, int at, int r) {
        for (int i = at; i < at + r; i++) {
            if (b[i] == '\n') {
                skipping = false;
                System.arraycopy(b, i, b, at, at + r - i);
                return at + r - i;
            }
        }
        return 0;
    }

    /** The parsing threads: daemons, so that a failure elsewhere never keeps the process alive. */
    private static final class Workers {
        private final Thread[] threads;
        private final ArrayDeque<Runnable> queue = new ArrayDeque<>();
        private boolean stopped;

        Workers(int n) {
            threads = new Thread[n];
            for (int i = 0; i < n; i++) {
                threads[i] = new Thread(new Runnable() {
                    @Override public void run() { work(); }
                }, "rt-read-" + i);
                threads[i].setDaemon(true);
                threads[i].start();
            }
        }

        synchronized void submit(Runnable r) {
            queue.add(r);
            notify();
        }

        synchronized void stop() {
            stopped = true;
            notifyAll();
        }

        private void work() {
            while (true) {
                Runnable r;
                synchronized (this) {
                    while (queue.isEmpty() && !stopped) {
                        try {
                            wait();
                        } catch (InterruptedException e) {
                            return;
                        }
                    }
                    if (queue.isEmpty()) return;
                    r = queue.poll();
                }
                r.run();
            }
        }
    }
}
