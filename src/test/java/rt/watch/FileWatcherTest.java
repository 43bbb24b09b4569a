package rt.watch;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.nio.file.attribute.FileTime;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.BlockingQueue;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class FileWatcherTest {
    @TempDir Path dir;
    /** What the watcher reported: the first file's text, or "unreadable: " and the exception. */
    private final BlockingQueue<String> reports = new LinkedBlockingQueue<>();
    private final List<Snapshot> snapshots = new ArrayList<>();
    private FileWatcher watcher;

    private final FileWatcher.Listener listener = new FileWatcher.Listener() {
        @Override
        public void changed(Snapshot s) {
            synchronized (snapshots) { snapshots.add(s); }
            reports.add(text(s, 0));
        }

        @Override
        public void unreadable(IOException e) { reports.add("unreadable: " + e); }
    };

    @AfterEach
    void stop() {
        if (watcher != null) watcher.close();
    }

    private Path file(String name, String text) throws IOException {
        return Files.writeString(dir.resolve(name), text);
    }

    private void watch(boolean events, Path... files) throws IOException {
        watcher = FileWatcher.start(Snapshot.read(List.of(files)), listener, events);
        assertThat(watcher.usesEvents()).isEqualTo(events);
    }

    private String next() throws InterruptedException {
        String r = reports.poll(5, TimeUnit.SECONDS);
        assertThat(r).as("a report within 5 s").isNotNull();
        return r;
    }

    static String text(Snapshot s, int part) {
        try {
            return new String(s.streams().get(part).readAllBytes(), StandardCharsets.UTF_8);
        } catch (IOException e) {
            throw new AssertionError(e);
        }
    }

    @Test
    void aSaveInPlaceIsReportedWithItsContent() throws Exception {
        Path f = file("a.rts", "one\n");
        watch(true, f);
        Files.writeString(f, "two\n");
        assertThat(next()).isEqualTo("two\n");
        Files.writeString(f, "three\n");
        assertThat(next()).isEqualTo("three\n");
    }

    @Test
    void aSaveByRenamingATemporaryFileOverItIsReported() throws Exception {
        Path f = file("a.rts", "one\n");
        watch(true, f);
        Path tmp = file(".a.rts.swp", "two\n");
        Files.move(tmp, f, StandardCopyOption.REPLACE_EXISTING, StandardCopyOption.ATOMIC_MOVE);
        assertThat(next()).isEqualTo("two\n");
        assertThat(reports.poll(400, TimeUnit.MILLISECONDS)).as("the temporary file is not ours").isNull();
    }

    @Test
    void aRemovedFileIsUnreadableAndItsReturnIsReportedEvenWithTheOldContent() throws Exception {
        Path f = file("a.rts", "one\n");
        watch(true, f);
        Files.delete(f);
        assertThat(next()).startsWith("unreadable: ").contains(NoSuchFileException.class.getName(), "a.rts");
        file("a.rts", "one\n");
        assertThat(next()).isEqualTo("one\n");
    }

    @Test
    void aTouchOrAnUnchangedSaveReportsNothing() throws Exception {
        Path f = file("a.rts", "one\n");
        watch(true, f);
        Files.setLastModifiedTime(f, FileTime.fromMillis(System.currentTimeMillis() + 5_000));
        Files.writeString(f, "one\n");
        assertThat(reports.poll(3 * FileWatcher.POLL_MILLIS, TimeUnit.MILLISECONDS)).isNull();
    }

    @Test
    void rapidSavesComeAsOneReportOfTheLastState() throws Exception {
        Path f = file("a.rts", "0\n");
        watch(true, f);
        for (int i = 1; i <= 20; i++) {
            Files.writeString(f, i + "\n");
            Thread.sleep(2);
        }
        List<String> got = new ArrayList<>();
        for (String r; (r = reports.poll(3 * FileWatcher.POLL_MILLIS, TimeUnit.MILLISECONDS)) != null; ) got.add(r);
        assertThat(got).isNotEmpty().endsWith("20\n");
        assertThat(got.size()).as("reports for 20 saves 2 ms apart: %s", got).isLessThanOrEqualTo(3);
    }

    @Test
    void withoutFileEventsThePollFindsSaves() throws Exception {
        Path f = file("a.rts", "one\n");
        watch(false, f);
        Files.writeString(f, "longer now\n");
        assertThat(next()).isEqualTo("longer now\n");
        Path tmp = file("tmp", "three\n");
        Files.move(tmp, f, StandardCopyOption.REPLACE_EXISTING);
        assertThat(next()).isEqualTo("three\n");
    }

    @Test
    void aSaveBetweenTheSnapshotAndTheStartIsNotMissed() throws Exception {
        Path f = file("a.rts", "one\n");
        Snapshot first = Snapshot.read(List.of(f));
        Files.writeString(f, "two, before the watcher started\n");
        watcher = FileWatcher.start(first, listener);
        assertThat(next()).isEqualTo("two, before the watcher started\n");
    }

    @Test
    void filesInSeveralDirectoriesAreFollowedAndTheChangedOneIsNamed() throws Exception {
        Path a = file("a.rts", "a\n");
        Path sub = Files.createDirectory(dir.resolve("sub"));
        Path b = Files.writeString(sub.resolve("b.rts"), "b\n");
        Snapshot first = Snapshot.read(List.of(a, b));
        watcher = FileWatcher.start(first, listener);
        Files.writeString(b, "b2\n");
        assertThat(next()).isEqualTo("a\n");
        Snapshot s;
        synchronized (snapshots) { s = snapshots.get(0); }
        assertThat(text(s, 1)).isEqualTo("b2\n");
        assertThat(s.digest().changedSince(first.digest())).containsExactly(b.toString());
        assertThat(s.names()).containsExactly(a.toString(), b.toString());
    }

    @Test
    void aSnapshotGivesTheTextOfAnyLineOfAnyPart() throws Exception {
        Path a = file("a.rts", "first\r\nsecond\n\nfourth");
        Snapshot s = Snapshot.read(List.of(a));
        assertThat(s.line(a.toString(), 1)).contains("first");
        assertThat(s.line(a.toString(), 2)).contains("second");
        assertThat(s.line(a.toString(), 3)).contains("");
        assertThat(s.line(a.toString(), 4)).contains("fourth");
        assertThat(s.line(a.toString(), 5)).isEmpty();
        assertThat(s.line(a.toString(), 2)).as("an earlier line after a later one").contains("second");
        assertThat(s.line("other.rts", 1)).isEmpty();
        assertThat(Snapshot.of("rts", "x\ny\n".getBytes(StandardCharsets.UTF_8)).line("rts", 2)).contains("y");
        assertThat(s.digest().sameContent(Snapshot.read(List.of(a)).digest())).isTrue();
        // a message on every line of a big file, asked in order (one pass over it), then an earlier part
        StringBuilder big = new StringBuilder();
        for (int i = 1; i <= 200_000; i++) big.append("line ").append(i).append('\n');
        Path b = file("b.rts", big.toString());
        Snapshot sb = Snapshot.read(List.of(a, b));
        for (int i = 1; i <= 200_000; i++) assertThat(sb.line(b.toString(), i)).contains("line " + i);
        assertThat(sb.line(a.toString(), 4)).contains("fourth");
    }
}
