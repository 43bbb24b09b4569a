package rt.cli;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@code --explain X,Y} and {@code --explain-format}: what reaches the output, and the usage errors. */
class MainExplainTest {
    @TempDir Path tmp;
    final ByteArrayOutputStream err = new ByteArrayOutputStream();

    static final String SCENE = "vv 0 0 -5 1 0 0\nss 0\nvv 0 5 0 0 0 0\npl 1 1\n";

    int run(String... args) { return Main.run(args, new PrintStream(err, true)); }

    Path scene() throws IOException {
        Path p = tmp.resolve("scene.rts");
        Files.writeString(p, SCENE);
        return p;
    }

    @Test
    void writesTheTreeOfEachPixelAsText() throws IOException {
        Path out = tmp.resolve("why.txt");
        assertThat(run("--size", "40x30", "--explain", "20,15", "--explain", "0,0", "-o", out.toString(), scene().toString()))
                .isZero();
        String text = Files.readString(out);
        assertThat(text).contains("pixel (20, 15) of 40x30, reference mode, 1 sample", "hit ss " + scene() + ":2",
                "light pl " + scene() + ":4", "pixel (0, 0) of 40x30", "misses everything: black", "rgb = round(255 * colour) = (0, 0, 0)");
        assertThat(err.toString()).isEmpty();
    }

    @Test
    void jsonIsOneDocumentALineWhoseRgbIsTheRenderedPixel() throws IOException {
        Path out = tmp.resolve("why.json"), png = tmp.resolve("img.png");
        assertThat(run("--size", "40x30", "--precise", "--spp", "4", "--explain", "20,15", "--explain", "21,12",
                "--explain-format", "json", "-o", out.toString(), scene().toString())).isZero();
        assertThat(run("--size", "40x30", "--precise", "--spp", "4", "-o", png.toString(), scene().toString())).isZero();
        List<String> docs = Files.readAllLines(out);
        assertThat(docs).hasSize(2);
        var image = ImageIO.read(png.toFile());
        ObjectMapper json = new ObjectMapper();
        for (String line : docs) {
            JsonNode d = json.readTree(line);
            int x = d.get("pixel").get(0).asInt(), y = d.get("pixel").get(1).asInt();
            int rgb = image.getRGB(x, y) & 0xffffff;
            assertThat(d.get("rgb").get(0).asInt() << 16 | d.get("rgb").get(1).asInt() << 8 | d.get("rgb").get(2).asInt()).isEqualTo(rgb);
            assertThat(d.get("mode").asText()).isEqualTo("precise");
            assertThat(d.get("samples")).hasSize(4);
        }
    }

    @Test
    void adaptiveSamplingIsExplainedPixelByPixel() throws IOException {
        Path out = tmp.resolve("why.txt");
        assertThat(run("--size", "40x30", "--adaptive", "--spp", "16", "--explain", "20,15", "-o", out.toString(), scene().toString()))
                .isZero();
        assertThat(Files.readString(out)).contains("adaptive sampling", "adaptive: refined to level", "threshold 2");
    }

    @Test
    void aPixelOutsideTheImageIsAUsageErrorNamingTheSize() throws IOException {
        assertThat(run("--size", "40x30", "--explain", "40,3", scene().toString())).isEqualTo(ExitCode.USAGE);
        assertThat(err.toString()).contains("pixel (40, 3) is outside the 40x30 image (x 0..39, y 0..29)");
        assertThat(run("--explain", "-1,3", scene().toString())).isEqualTo(ExitCode.USAGE);
        assertThat(err.toString()).contains("outside the 512x512 image");
    }

    @Test
    void aMalformedPixelIsAUsageError() throws IOException {
        for (String bad : new String[] {"3", "3,4,5", "a,b", "3;4", "", "1.5,2"}) {
            err.reset();
            assertThat(run("--explain", bad, scene().toString())).as(bad).isEqualTo(ExitCode.USAGE);
            assertThat(err.toString()).as(bad).contains("is not a pixel X,Y");
        }
    }

    @Test
    void explainWithAWindowOrAnOutputDirOrAnUnknownFormatIsAUsageError() throws IOException {
        assertThat(run("--window", "--explain", "1,1", scene().toString())).isEqualTo(ExitCode.USAGE);
        assertThat(err.toString()).contains("cannot be used with --window");
        assertThat(run("--output-dir", tmp.resolve("out").toString(), "--explain", "1,1", scene().toString())).isEqualTo(ExitCode.USAGE);
        assertThat(err.toString()).contains("--explain writes an explanation, not images; it cannot be used with --output-dir");
        assertThat(tmp.resolve("out")).doesNotExist();
        assertThat(run("--explain", "1,1", "--explain-format", "xml", scene().toString())).isEqualTo(ExitCode.USAGE);
        assertThat(err.toString()).contains("--explain-format must be text or json");
    }

    @Test
    void optionsThatDoNothingWithExplainAreWarnedAbout() throws IOException {
        assertThat(run("--stats", "--explain", "1,1", "-o", tmp.resolve("a.txt").toString(), scene().toString())).isZero();
        assertThat(err.toString()).contains("--stats has no effect with --explain");
        err.reset();
        assertThat(run("--explain-format", "json", "-o", tmp.resolve("a.png").toString(), scene().toString())).isZero();
        assertThat(err.toString()).contains("--explain-format has no effect without --explain");
    }
}
