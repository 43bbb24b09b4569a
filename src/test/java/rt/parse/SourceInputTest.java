package rt.parse;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

class SourceInputTest {
    private static SourceInput parts(String... nameAndText) {
        List<String> names = new ArrayList<>();
        List<InputStream> streams = new ArrayList<>();
        for (int i = 0; i < nameAndText.length; i += 2) {
            names.add(nameAndText[i]);
            streams.add(new ByteArrayInputStream(nameAndText[i + 1].getBytes(StandardCharsets.UTF_8)));
        }
        return SourceInput.of(names, streams);
    }

    @Test
    void messagesNameTheFileAndItsOwnLine() throws IOException {
        SourceInput in = parts("a.rts", "vv 0 0 0 1 0 0\nbogus\n", "b.rts", "## model\n\nss 7\nwhat\n");
        ReadResult r = SceneReader.read(in);
        assertThat(r.diagnostics()).extracting(d -> d.format(r.sources())).containsExactly(
                "a.rts:2: warning: unknown line type 'bogus'; line ignored",
                "b.rts:3: error: ss: vertex index 7 does not exist (the input has 1 vertices, 0..0); left out",
                "b.rts:4: warning: unknown line type 'what'; line ignored");
        assertThat(r.diagnostics()).extracting(Diagnostic::line).containsExactly(2, 5, 6);
    }

    @Test
    void aMessageThatNamesAnotherLineNamesItInItsOwnFile() throws IOException {
        SourceInput in = parts("a.rts", "## models\nso m\nvv 0 0 0 1 0 0\n", "b.rts", "so n\neo x\nso m\neo x\neo x\nso k\nso j\n");
        ReadResult r = SceneReader.read(in);
        assertThat(r.diagnostics()).extracting(d -> d.format(r.sources())).contains(
                "b.rts:1: error: so: model 'm' (line 2 of a.rts) is still open; models cannot be nested, line ignored",
                "b.rts:3: error: so: model 'm' is already defined at line 2 of a.rts; this definition cannot be instanced by name",
                "b.rts:7: error: so: model 'k' (line 6) is still open; models cannot be nested, line ignored");
        // standard input keeps the line of the whole input, as the text has it
        assertThat(r.diagnostics()).extracting(Diagnostic::format)
                .contains("rts:4: error: so: model 'm' (line 2) is still open; models cannot be nested, line ignored",
                        "rts:10: error: so: model 'k' (line 9) is still open; models cannot be nested, line ignored");
    }

    @Test
    void aFileWithoutAFinalLineEndDoesNotRunIntoTheNext() throws IOException {
        SourceInput in = parts("a.rts", "vv 0 0 -5 1 0 0", "b.rts", "ss 0\nnope");
        ReadResult r = SceneReader.read(in);
        assertThat(r.scene().root().surfaces()).hasSize(1);
        assertThat(r.lines()).isEqualTo(3);
        assertThat(r.diagnostics()).extracting(d -> d.format(r.sources()))
                .containsExactly("b.rts:2: warning: unknown line type 'nope'; line ignored");
    }

    @Test
    void emptyFilesHoldNoLines() throws IOException {
        SourceInput in = parts("empty.rts", "", "b.rts", "x\n", "also-empty.rts", "", "c.rts", "\r\ny\r\n");
        ReadResult r = SceneReader.read(in);
        assertThat(r.diagnostics()).extracting(d -> d.format(r.sources())).containsExactly(
                "b.rts:1: warning: unknown line type 'x'; line ignored",
                "c.rts:2: warning: unknown line type 'y'; line ignored");
    }

    @Test
    void standardInputKeepsTheLineOfTheWholeInput() throws IOException {
        SourceInput in = SourceInput.of(new ByteArrayInputStream("\n\nbad\n".getBytes(StandardCharsets.UTF_8)));
        ReadResult r = SceneReader.read(in);
        assertThat(r.sources().isFiles()).isFalse();
        assertThat(r.diagnostics().get(0).format(r.sources())).isEqualTo("rts:3: warning: unknown line type 'bad'; line ignored");
    }

    @Test
    void linesAreSplitByteForByteAsOneStreamWouldBe() throws IOException {
        // reading in one-byte steps must give the same line starts as big chunks
        SourceInput in = parts("a", "1\n2", "b", "3\n", "c", "4");
        StringBuilder all = new StringBuilder();
        for (int c; (c = in.read()) >= 0; ) all.append((char) c);
        assertThat(all.toString()).isEqualTo("1\n2\n3\n4");
        SourceMap m = in.map();
        assertThat(List.of(m.locate(1), m.locate(2), m.locate(3), m.locate(4))).containsExactly("a:1", "a:2", "b:1", "c:1");
    }
}
