package rt.compare;

import static org.assertj.core.api.Assertions.assertThat;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.awt.image.BufferedImage;
import java.io.ByteArrayOutputStream;
import java.io.File;
import java.io.IOException;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Stream;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import rt.cli.Main;
import rt.render.Image;

/**
 * The {@code --report} page, moved away from where it was written (as a zip would move it),
 * opened in a real browser: Chromium in headless mode takes a screenshot, and the screenshot
 * must show the expected image, the actual one and the heat map side by side, in that order,
 * with the failing pair above the passing one. A broken image path leaves its colours out of
 * the screenshot and fails the test. Skipped only where no Chromium is installed
 * ({@code apt-get install chromium}; {@code .ci/run} installs it).
 */
class HtmlReportBrowserTest {
    // distinctive colours: the failing pair "off" (expected E; actual E on the left half, A on the
    // right, 64 levels of blue away) and the passing pair "alike" (C on both sides)
    static final int E = 0xfae678, A = 0xfae6b8, C = 0x64f0fa, W = 120, H = 90;

    @TempDir Path tmp;
    Path page;

    @BeforeEach
    void writeTheReportAndMoveIt() throws IOException {
        Image expected = TestImages.solid(W, H, E);
        TestImages.write(expected, tmp.resolve("exp/off.png"));
        TestImages.write(TestImages.painted(expected, W / 2, 0, W, H, A), tmp.resolve("act/off.png"));
        TestImages.write(TestImages.solid(W, H, C), tmp.resolve("exp/alike.png"));
        TestImages.write(TestImages.solid(W, H, C), tmp.resolve("act/alike.png"));
        ByteArrayOutputStream sink = new ByteArrayOutputStream();
        PrintStream quiet = new PrintStream(sink, true, StandardCharsets.UTF_8);
        int status = Main.run(new String[] {"compare", "--report", tmp.resolve("out/report.html").toString(),
            tmp.resolve("exp").toString(), tmp.resolve("act").toString()}, quiet, quiet);
        assertThat(status).as("compare's exit status; output:%n%s", sink).isEqualTo(1);

        // move the page and its folder elsewhere and remove everything it was made from
        Path moved = Files.createDirectories(tmp.resolve("elsewhere/deeper"));
        Files.move(tmp.resolve("out/report.html"), moved.resolve("report.html"));
        Files.move(tmp.resolve("out/report-files"), moved.resolve("report-files"));
        for (String gone : List.of("exp", "act", "out")) deleteTree(tmp.resolve(gone));
        page = moved.resolve("report.html");
    }

    @Test
    void everyImageThePageNamesIsBesideIt() throws IOException {
        String html = Files.readString(page);
        Matcher m = Pattern.compile("<img src=\"([^\"]+)\"").matcher(html);
        List<String> sources = new ArrayList<>();
        while (m.find()) sources.add(m.group(1));
        assertThat(sources).hasSize(6); // two pairs: expected, actual, heat map
        for (String src : sources) {
            assertThat(src).doesNotStartWith("/").doesNotContain(":");
            assertThat(page.resolveSibling(java.net.URLDecoder.decode(src, StandardCharsets.UTF_8))).isRegularFile();
        }
        assertThat(html.indexOf("id=\"pair-off\"")).as("worst first").isLessThan(html.indexOf("id=\"pair-alike\""));
    }

    @Test
    void aBrowserShowsThePicturesSideBySideWorstFirst() throws Exception {
        String chromium = chromium();
        assumeTrue(chromium != null, "no Chromium found (looked for $RT_CHROMIUM, chromium, chromium-browser, google-chrome on PATH):"
                + " the report's browser check is skipped; install it with: apt-get install chromium");
        Path shot = tmp.resolve("shot.png");
        Process p = new ProcessBuilder(chromium, "--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars", "--no-first-run",
                "--user-data-dir=" + tmp.resolve("profile"), "--window-size=1200,1600", "--screenshot=" + shot,
                page.toUri().toString()).redirectErrorStream(true).redirectOutput(tmp.resolve("chromium.log").toFile()).start();
        assertThat(p.waitFor(120, TimeUnit.SECONDS)).as("chromium finished within 120 s").isTrue();
        assertThat(shot).as("screenshot; chromium said:%n%s", Files.readString(tmp.resolve("chromium.log"))).isRegularFile();
        BufferedImage s = ImageIO.read(shot.toFile());
        Files.createDirectories(Path.of("target"));
        Files.copy(shot, Path.of("target", "compare-report-screenshot.png"), StandardCopyOption.REPLACE_EXISTING); // to look at

        Region expected = Region.of(s, E), actual = Region.of(s, A), heat = Region.of(s, HeatMap.colour(64)),
                equalPart = Region.of(s, HeatMap.background(E)), alike = Region.of(s, C), alikeHeat = Region.of(s, HeatMap.background(C));
        for (Region r : List.of(expected, actual, heat, equalPart, alike, alikeHeat)) {
            assertThat(r.pixels).as("pixels of %06x in the screenshot (an image that does not show leaves its colours out)", r.rgb)
                    .isGreaterThan(5000);
        }
        // "off": expected | actual (E on its left half, A on its right) | heat map (dimmed E, then red)
        assertThat(actual.minX).as("the actual image's changed half lies right of the expected colour").isGreaterThan(expected.maxX - 2);
        assertThat(equalPart.minX).as("the heat map lies right of the actual image").isGreaterThan(actual.maxX);
        assertThat(heat.minX).as("the heat map's red half lies right of its equal half").isGreaterThan(equalPart.maxX - 2);
        assertThat(heat.maxY).as("the failing pair is shown above the passing one").isLessThan(alike.minY);
        assertThat(alikeHeat.minY).isGreaterThan(heat.maxY);
    }

    /** Where a colour (±3 per channel) fills rows of the screenshot: rows with at least 40 such pixels, so text and legend swatches do not count. */
    record Region(int rgb, long pixels, int minX, int maxX, int minY, int maxY) {
        static Region of(BufferedImage s, int rgb) {
            long n = 0;
            int minX = Integer.MAX_VALUE, maxX = -1, minY = Integer.MAX_VALUE, maxY = -1;
            for (int y = 0; y < s.getHeight(); y++) {
                int count = 0, lo = Integer.MAX_VALUE, hi = -1;
                for (int x = 0; x < s.getWidth(); x++) {
                    if (near(s.getRGB(x, y), rgb)) {
                        count++;
                        lo = Math.min(lo, x);
                        hi = Math.max(hi, x);
                    }
                }
                if (count < 40) continue;
                n += count;
                minX = Math.min(minX, lo);
                maxX = Math.max(maxX, hi);
                minY = Math.min(minY, y);
                maxY = Math.max(maxY, y);
            }
            return new Region(rgb, n, minX, maxX, minY, maxY);
        }

        static boolean near(int p, int q) {
            for (int shift = 0; shift <= 16; shift += 8) if (Math.abs((p >> shift & 255) - (q >> shift & 255)) > 3) return false;
            return true;
        }
    }

    static String chromium() {
        String given = System.getenv("RT_CHROMIUM");
        if (given != null && new File(given).canExecute()) return given;
        for (String dir : System.getenv().getOrDefault("PATH", "").split(File.pathSeparator)) {
            for (String name : List.of("chromium", "chromium-browser", "google-chrome", "google-chrome-stable")) {
                File f = new File(dir, name);
                if (f.canExecute()) return f.getPath();
            }
        }
        return null;
    }

    static void deleteTree(Path root) throws IOException {
        try (Stream<Path> files = Files.walk(root)) {
            for (Path f : files.sorted(Comparator.reverseOrder()).toList()) Files.delete(f);
        }
    }
}
