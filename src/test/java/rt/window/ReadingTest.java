package rt.window;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import rt.parse.Diagnostic.Severity;
import rt.watch.Snapshot;

class ReadingTest {
    static final String GOOD = "vv 0 0 -6 1 0 0\nss 0\n";

    @TempDir Path dir;

    private Reading read(String... texts) throws IOException {
        Path[] files = new Path[texts.length];
        for (int i = 0; i < texts.length; i++) files[i] = Files.writeString(dir.resolve("f" + i + ".rts"), texts[i]);
        return Reading.of(Snapshot.read(List.of(files)));
    }

    @Test
    void messagesNameTheirFileAndLineAndCarryTheLineText() throws IOException {
        Reading r = read(GOOD, "vv 0 0 0 1 0 0\nbogus 1 2\nss 9\n");
        Path f1 = dir.resolve("f1.rts");
        assertThat(r.messages()).extracting(Message::location).containsExactly(f1 + ":2", f1 + ":3");
        assertThat(r.messages()).extracting(Message::sourceLine).containsExactly("bogus 1 2", "ss 9");
        assertThat(r.messages()).extracting(Message::severity).containsExactly(Severity.WARNING, Severity.ERROR);
        assertThat(r.messages().get(0).text()).startsWith(f1 + ":2: warning: unknown line type");
        assertThat(r.counts()).isEqualTo("1 error, 1 warning");
        assertThat(r.errors()).isEqualTo(1);
    }

    @Test
    void standardInputIsNamedRts() {
        Reading r = Reading.of(Snapshot.of("rts", "ss 3\n".getBytes(StandardCharsets.UTF_8)));
        assertThat(r.messages()).extracting(Message::location).containsExactly("rts:1");
        assertThat(r.messages().get(0).sourceLine()).isEqualTo("ss 3");
    }

    @Test
    void warningsAloneAreShown() throws IOException {
        Reading onScreen = read(GOOD);
        Reading next = read(GOOD + "vv 1 2\nsm 1 1 1 500\n");
        assertThat(next.warnings()).isEqualTo(2);
        assertThat(next.reasonNotShown(onScreen, false)).isEmpty();
        assertThat(next.reasonNotShown(onScreen, true)).hasValue("it has 2 warnings (--strict)");
        assertThat(onScreen.reasonNotShown(next, true)).isEmpty();
    }

    @Test
    void aNewErrorHoldsTheSaveBackButAnErrorTheSceneOnScreenHadDoesNot() throws IOException {
        Reading clean = read(GOOD);
        Reading broken = read(GOOD + "ss 7\n");
        assertThat(broken.reasonNotShown(clean, false)).hasValueSatisfying(s -> assertThat(s).contains("1 error", "had none"));
        // the user leaves that error alone and edits elsewhere: the next saves are shown
        Reading edited = read("vv 0 1 -6 1 0 0\nss 0\nss 7\n");
        assertThat(edited.reasonNotShown(broken, false)).isEmpty();
        // a second error on top is held back; fixing one is shown
        assertThat(read(GOOD + "ss 7\nss 8\n").reasonNotShown(broken, false)).isPresent();
        assertThat(clean.reasonNotShown(broken, false)).isEmpty();
    }

    @Test
    void aHalfWrittenFileIsHeldBack() throws IOException {
        Reading onScreen = read("so m\n" + GOOD + "eo\nio m\n");
        assertThat(read("so m\nvv 0 0 -6 1 0 0\n").reasonNotShown(onScreen, false)).as("a model left open").isPresent();
        assertThat(read("").reasonNotShown(onScreen, false)).as("emptied").hasValueSatisfying(s -> assertThat(s).contains("no surfaces"));
        assertThat(read("vv 0 0 -6 1 0 0\n").reasonNotShown(onScreen, false)).as("surfaces cut off").isPresent();
        // a scene that never had surfaces may stay without them
        assertThat(read("vv 0 0 0 0 0 1\n").reasonNotShown(read(""), false)).isEmpty();
    }

    @Test
    void anUnreadableFileIsHeldBackWithOneMessageNamingIt() throws IOException {
        Reading r = Reading.unreadable(new NoSuchFileException("scene.rts"));
        assertThat(r.readable()).isFalse();
        assertThat(r.messages()).singleElement().satisfies(m -> {
            assertThat(m.location()).isEqualTo("scene.rts");
            assertThat(m.text()).isEqualTo("scene.rts: error: cannot read it: no such file");
        });
        assertThat(r.reasonNotShown(read(GOOD), false)).isPresent();
    }
}
