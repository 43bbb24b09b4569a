package rt.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import rt.compare.HeatMap;
import rt.compare.TestImages;
import rt.render.Image;

/** {@code rt compare}: lines, summary, exit statuses, heat maps. */
class CompareCommandTest {
    @TempDir Path tmp;
    final ByteArrayOutputStream out = new ByteArrayOutputStream(), err = new ByteArrayOutputStream();

    int compare(String... args) {
        out.reset();
        err.reset();
        String[] all = new String[args.length + 1];
        all[0] = "compare";
        System.arraycopy(args, 0, all, 1, args.length);
        return Main.run(all, new PrintStream(out, true, StandardCharsets.UTF_8), new PrintStream(err, true, StandardCharsets.UTF_8));
    }

    String out() { return out.toString(StandardCharsets.UTF_8); }
    String err() { return err.toString(StandardCharsets.UTF_8); }

    static final Image GREY = TestImages.solid(10, 10, 0x808080);

    Path png(String path, Image image) throws IOException { return TestImages.write(image, tmp.resolve(path)); }

    @Test
    void equalFilesAreOk() throws IOException {
        Path a = png("a.png", GREY), b = png("b.png", GREY);
        assertThat(compare(a.toString(), b.toString())).isEqualTo(ExitCode.OK);
        assertThat(out()).contains("b  max   0  >1:       0 px   0.0000 %  psnr    inf dB  ok")
                .contains("1 pair: 1 ok, 0 FAIL (ok: no pixel more than 1 level off)");
        assertThat(err()).isEmpty();
    }

    @Test
    void maxAndFracSetWhatIsWithin() throws IOException {
        Path e = png("e.png", GREY), a = png("a.png", TestImages.painted(GREY, 0, 0, 2, 1, 0x808085)); // 2 % of pixels 5 levels off
        assertThat(compare(e.toString(), a.toString())).isEqualTo(ExitCode.DIFFERENT);
        assertThat(out()).contains("max   5  >1:       2 px   2.0000 %").contains("FAIL").contains("0 ok, 1 FAIL");
        assertThat(compare("--max", "5", e.toString(), a.toString())).isEqualTo(ExitCode.OK);
        assertThat(compare("--frac", "1.5", e.toString(), a.toString())).isEqualTo(ExitCode.DIFFERENT);
        assertThat(compare("--frac", "2", e.toString(), a.toString())).isEqualTo(ExitCode.OK);
        assertThat(out()).contains("at most 2 % of pixels more than 1 level off");
    }

    @Test
    void foldersAreMatchedByNameAndAMissingImageFails() throws IOException {
        png("exp/same.png", GREY);
        png("exp/off.png", GREY);
        png("exp/only-expected.png", GREY);
        png("act/same.png", GREY);
        png("act/off.png", TestImages.painted(GREY, 3, 4, 4, 5, 0x8080ff));
        png("act/only-actual.png", GREY);
        Files.writeString(tmp.resolve("act/notes.txt"), "not an image, not a .png: ignored");
        assertThat(compare(tmp.resolve("exp").toString(), tmp.resolve("act").toString())).isEqualTo(ExitCode.DIFFERENT);
        assertThat(out().lines().toList()).hasSize(5);
        assertThat(out()).containsPattern("(?m)^off +max 127 .* FAIL$")
                .containsPattern("(?m)^same +max   0 .* ok$")
                .containsPattern("(?m)^only-expected +FAIL: missing on the actual side")
                .containsPattern("(?m)^only-actual +FAIL: missing on the expected side")
                .contains("4 pairs: 1 ok, 3 FAIL").contains("worst: ");
    }

    @Test
    void foldersWithNoImagesFail() throws IOException {
        Files.createDirectories(tmp.resolve("e"));
        Files.createDirectories(tmp.resolve("a"));
        assertThat(compare(tmp.resolve("e").toString(), tmp.resolve("a").toString())).isEqualTo(ExitCode.DIFFERENT);
        assertThat(err()).contains("no .png files in");
    }

    @Test
    void aSizeMismatchFailsWithAClearMessage() throws IOException {
        Path e = png("e.png", GREY), a = png("a.png", TestImages.solid(12, 10, 0x808080));
        assertThat(compare(e.toString(), a.toString())).isEqualTo(ExitCode.DIFFERENT);
        assertThat(out()).contains("FAIL: size 12x10, expected 10x10");
    }

    @Test
    void anUnreadableImageOrAMissingPathIsExit3() throws IOException {
        Path e = png("e.png", GREY), bad = Files.writeString(tmp.resolve("bad.png"), "no PNG here");
        assertThat(compare(e.toString(), bad.toString())).isEqualTo(ExitCode.IO);
        assertThat(out()).contains("error: cannot read " + bad);
        assertThat(compare(e.toString(), tmp.resolve("nowhere.png").toString())).isEqualTo(ExitCode.IO);
        assertThat(err()).contains("nowhere.png: no such file or folder");
        // in folder mode the other pairs are still compared
        png("x/good.png", GREY);
        png("y/good.png", GREY);
        png("x/bad.png", GREY);
        Files.writeString(tmp.resolve("y/bad.png"), "broken");
        assertThat(compare(tmp.resolve("x").toString(), tmp.resolve("y").toString())).isEqualTo(ExitCode.IO);
        assertThat(out()).containsPattern("(?m)^good +max   0 .* ok$").containsPattern("(?m)^bad +error: cannot read");
    }

    @Test
    void badCommandLinesAreExit2() throws IOException {
        Path e = png("e.png", GREY);
        Files.createDirectories(tmp.resolve("dir"));
        assertThat(compare(e.toString(), tmp.resolve("dir").toString())).isEqualTo(ExitCode.USAGE);
        assertThat(err()).contains("both be image files or both be folders");
        Path a = png("a.png", GREY);
        assertThat(compare("--heat", a.toString(), e.toString(), a.toString())).isEqualTo(ExitCode.USAGE);
        assertThat(err()).contains("would overwrite the images being compared");
        assertThat(compare("--max", "-1", e.toString(), e.toString())).isEqualTo(ExitCode.USAGE);
        assertThat(err()).contains("--max must be a level from 0 to 255");
        assertThat(compare("--frac", "101", e.toString(), e.toString())).isEqualTo(ExitCode.USAGE);
        assertThat(compare("--frac", "NaN", e.toString(), e.toString())).isEqualTo(ExitCode.USAGE);
        assertThat(compare(e.toString())).isEqualTo(ExitCode.USAGE);
        assertThat(err()).contains("Try 'rt compare --help'");
        assertThat(compare("--bogus", e.toString(), e.toString())).isEqualTo(ExitCode.USAGE);
        // render options before the subcommand would be dropped: refused instead
        assertThat(Main.run(new String[] {"--size", "8x8", "compare", e.toString(), e.toString()},
                new PrintStream(out, true, StandardCharsets.UTF_8), new PrintStream(err, true, StandardCharsets.UTF_8)))
                .isEqualTo(ExitCode.USAGE);
        assertThat(err()).contains("'compare' must come first");
        assertThat(err()).doesNotContain("Exception");
    }

    @Test
    void helpDocumentsEveryOptionAndTheExitStatuses() {
        assertThat(compare("--help")).isEqualTo(ExitCode.OK);
        assertThat(out()).contains("EXPECTED").contains("ACTUAL").contains("--max").contains("--frac").contains("--heat")
                .contains("--report").contains("Exit status").contains("  3  ");
    }

    @Test
    void theHeatMapOfTwoFilesIsAPngOfTheSameSize() throws IOException {
        Path e = png("e.png", GREY), a = png("a.png", TestImages.painted(GREY, 3, 4, 5, 6, 0x8080c0)), heat = tmp.resolve("h/heat.png");
        assertThat(compare("--heat", heat.toString(), e.toString(), a.toString())).isEqualTo(ExitCode.DIFFERENT);
        var img = ImageIO.read(heat.toFile());
        assertThat(img.getWidth()).isEqualTo(10);
        assertThat(img.getHeight()).isEqualTo(10);
        assertThat(img.getRGB(0, 0) & 0xffffff).isEqualTo(HeatMap.background(0x808080));
        assertThat(img.getRGB(3, 4) & 0xffffff).isEqualTo(HeatMap.colour(64));
    }

    @Test
    void theHeatMapsOfFoldersGoIntoAFolder() throws IOException {
        png("exp/one.png", GREY);
        png("exp/two.png", GREY);
        png("act/one.png", GREY);
        png("act/two.png", TestImages.solid(10, 10, 0x818080));
        assertThat(compare("--heat", tmp.resolve("heat").toString(), tmp.resolve("exp").toString(), tmp.resolve("act").toString()))
                .isEqualTo(ExitCode.OK);
        assertThat(ImageIO.read(tmp.resolve("heat/one.png").toFile()).getRGB(5, 5) & 0xffffff).isEqualTo(HeatMap.background(0x808080));
        assertThat(ImageIO.read(tmp.resolve("heat/two.png").toFile()).getRGB(5, 5) & 0xffffff).isEqualTo(HeatMap.colour(1));
    }

    @Test
    void anUnwritableReportIsExit3() throws IOException {
        Path e = png("e.png", GREY);
        Path blocker = Files.writeString(tmp.resolve("file"), "a file where the report's folder would go");
        assertThat(compare("--report", blocker.resolve("r.html").toString(), e.toString(), e.toString())).isEqualTo(ExitCode.IO);
        assertThat(err()).contains("cannot write the report: " + blocker).doesNotContain("Exception");
    }
}
