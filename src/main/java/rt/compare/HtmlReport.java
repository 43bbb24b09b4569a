package rt.compare;

import java.io.IOException;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Locale;
import java.util.Set;
import rt.compare.PairResult.Verdict;
import rt.render.Image;

/**
 * {@code --report FILE.html}: one page that shows, for every pair and worst first, the
 * expected image, the actual one and the heat map side by side with the figures. The images
 * go into a folder beside the page, {@code FILE-files/}, and the page names them by relative
 * paths: the page and its folder can be moved, zipped or mailed together and open anywhere,
 * with no server and no script.
 */
public final class HtmlReport implements HeatSink {
    private final Path page, assets;
    private final Set<String> heatMaps = new HashSet<>();

    /** A report to be written to {@code page}; its images go to {@code NAME-files/} beside it. */
    public HtmlReport(Path page) {
        this.page = page.toAbsolutePath().normalize();
        this.assets = this.page.resolveSibling(Pair.stem(this.page.getFileName().toString()) + "-files");
    }

    /** The folder of the page's images. */
    public Path assets() { return assets; }

    @Override
    public void accept(Pair pair, Image heat) throws IOException {
        ImageFiles.write(heat, assets.resolve(pair.name() + "-heat.png"));
        heatMaps.add(pair.name());
    }

    /** Copies the compared images beside the page and writes the page. */
    public void write(List<PairResult> results, Tolerance tolerance, String expectedLabel, String actualLabel) throws IOException {
        Files.createDirectories(assets);
        List<PairResult> worstFirst = new ArrayList<>(results);
        worstFirst.sort(PairResult.WORST_FIRST);
        long failed = results.stream().filter(r -> r.verdict().failed()).count();

        StringBuilder h = new StringBuilder(8192);
        h.append("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n")
                .append("<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n")
                .append("<title>rt compare: ").append(esc(actualLabel)).append(" against ").append(esc(expectedLabel)).append("</title>\n")
                .append(STYLE).append("</head>\n<body>\n<h1>rt compare</h1>\n")
                .append("<p>expected: <code>").append(esc(expectedLabel)).append("</code><br>actual: <code>")
                .append(esc(actualLabel)).append("</code></p>\n")
                .append("<p class=\"summary\"><b>").append(results.size()).append(results.size() == 1 ? " pair" : " pairs")
                .append(": ").append(results.size() - failed).append(" ok, <span class=\"").append(failed > 0 ? "bad" : "")
                .append("\">").append(failed).append(" FAIL</span></b>. A pair is ok with ")
                .append(esc(tolerance.describe())).append(" (in any of red, green, blue; levels 0–255). Worst first.</p>\n");
        legend(h);
        index(h, worstFirst, tolerance);
        for (PairResult r : worstFirst) section(h, r);
        h.append("</body>\n</html>\n");

        Files.createDirectories(page.getParent());
        try (Writer w = Files.newBufferedWriter(page, StandardCharsets.UTF_8)) {
            w.write(h.toString());
        }
    }

    private static final String STYLE = """
            <style>
            body { font: 15px/1.45 system-ui, -apple-system, "Segoe UI", sans-serif; margin: 1.2em 2em; color: #1d1d1f; background: #fff; }
            h1 { font-size: 1.5em; margin: 0 0 .4em; }
            code { font-size: .95em; }
            .bad, .FAIL, .error { color: #c4001a; }
            .ok { color: #08752e; }
            table.index { border-collapse: collapse; margin: .8em 0 1.2em; }
            table.index td, table.index th { padding: .15em .8em; text-align: right; border-bottom: 1px solid #e3e3e3; }
            table.index td:first-child, table.index th:first-child { text-align: left; }
            .legend span.sw { display: inline-block; width: 1.1em; height: 1.1em; vertical-align: -.2em; border: 1px solid #999; }
            .legend span.lv { margin: 0 .7em 0 .25em; }
            section.pair { border-top: 1px solid #ccc; margin-top: 1.4em; padding-top: .6em; }
            section.pair h2 { font-size: 1.15em; margin: 0 0 .2em; }
            .figures { margin: 0 0 .6em; color: #444; }
            .images { display: grid; grid-template-columns: repeat(3, minmax(0, 1fr)); gap: 12px; max-width: 1800px; }
            figure { margin: 0; }
            .frame { position: relative; }
            .frame .mark { position: absolute; width: 26px; height: 26px; margin: -14px 0 0 -14px; border: 2px solid #ff00ff;
                           border-radius: 50%; box-shadow: 0 0 0 2px #000; pointer-events: none; }
            figure img { display: block; width: 100%; height: auto; image-rendering: pixelated; border: 1px solid #bbb; background: #eee; }
            figcaption { font-size: .9em; color: #555; margin-top: .2em; }
            .none { border: 1px dashed #bbb; padding: 2em 1em; color: #777; text-align: center; }
            </style>
            """;

    private static void legend(StringBuilder h) {
        h.append("<p class=\"legend\">heat map: <span class=\"sw\" style=\"background:")
                .append(HeatMap.css(HeatMap.background(0xd0d0d0))).append("\"></span><span class=\"lv\">equal (the expected image, dimmed)</span>");
        h.append(" differs by ");
        for (int d : HeatMap.LEGEND) {
            h.append("<span class=\"sw\" style=\"background:").append(HeatMap.css(HeatMap.colour(d))).append("\"></span><span class=\"lv\">")
                    .append(d).append("</span>");
        }
        h.append(" levels</p>\n");
    }

    private static void index(StringBuilder h, List<PairResult> rs, Tolerance t) {
        h.append("<table class=\"index\">\n<tr><th>image</th><th></th><th>largest</th><th>pixels &gt; ").append(t.levels())
                .append("</th><th>PSNR dB</th></tr>\n");
        for (PairResult r : rs) {
            Difference d = r.difference();
            h.append("<tr><td><a href=\"#").append(esc(anchor(r))).append("\">").append(esc(r.pair().name())).append("</a></td><td class=\"")
                    .append(verdictWord(r)).append("\">").append(verdictWord(r)).append("</td>");
            if (d == null) {
                h.append("<td colspan=\"3\">").append(esc(r.problem())).append("</td>");
            } else {
                h.append("<td>").append(d.largest()).append("</td><td>").append(d.over()).append(" (")
                        .append(Figures.percent(d.percentOver())).append(" %)</td><td>").append(Figures.psnr(d.psnr())).append("</td>");
            }
            h.append("</tr>\n");
        }
        h.append("</table>\n");
    }

    private void section(StringBuilder h, PairResult r) throws IOException {
        Pair p = r.pair();
        boolean readable = r.verdict() != Verdict.UNREADABLE;
        String expected = readable ? copy(p.expected(), p.name() + "-expected") : null;
        String actual = readable ? copy(p.actual(), p.name() + "-actual") : null;
        String heat = heatMaps.contains(p.name()) ? p.name() + "-heat.png" : null;
        h.append("<section class=\"pair\" id=\"").append(esc(anchor(r))).append("\">\n<h2>").append(esc(p.name()))
                .append(" <span class=\"").append(verdictWord(r)).append("\">").append(verdictWord(r)).append("</span></h2>\n")
                .append("<p class=\"figures\">").append(esc(r.figures())).append("</p>\n<div class=\"images\">\n");
        Difference d = r.difference();
        figure(h, expected, "expected", p.expected(), d, false);
        figure(h, actual, "actual", p.actual(), d, false);
        figure(h, heat, "heat map", null, d, true);
        h.append("</div>\n</section>\n");
    }

    /** One image with its caption; {@code ring}: circle the largest difference, however small it is. */
    private void figure(StringBuilder h, String file, String caption, Path source, Difference d, boolean ring) {
        h.append("<figure>");
        if (file == null) {
            h.append("<div class=\"none\">no ").append(caption).append("</div>");
        } else {
            String src = href(file);
            h.append("<div class=\"frame\"><a href=\"").append(src).append("\"><img src=\"").append(src).append("\" alt=\"").append(caption).append("\"");
            if (d != null) h.append(" width=\"").append(d.width()).append("\" height=\"").append(d.height()).append("\"");
            h.append("></a>");
            if (ring && d != null && d.largest() > 0) {
                h.append(String.format(Locale.ROOT, "<span class=\"mark\" style=\"left:%.3f%%;top:%.3f%%\" title=\"largest difference %d at (%d, %d)\"></span>",
                        100.0 * (d.largestX() + 0.5) / d.width(), 100.0 * (d.largestY() + 0.5) / d.height(), d.largest(), d.largestX(), d.largestY()));
            }
            h.append("</div>");
        }
        h.append("<figcaption>").append(caption);
        if (source != null) h.append(": <code>").append(esc(source.toString())).append("</code>");
        h.append("</figcaption></figure>\n");
    }

    /** Copies an input image beside the page, keeping its extension; the copy's file name, or null if there is none. */
    private String copy(Path source, String base) throws IOException {
        if (source == null) return null;
        String name = source.getFileName().toString();
        int dot = name.lastIndexOf('.');
        String file = base + (dot > 0 ? name.substring(dot).toLowerCase(Locale.ROOT) : "");
        Files.copy(source, assets.resolve(file), StandardCopyOption.REPLACE_EXISTING);
        return file;
    }

    /** The relative URL of a file in the assets folder, each path segment percent-encoded. */
    private String href(String file) { return encode(assets.getFileName().toString()) + "/" + encode(file); }

    private static String encode(String segment) {
        StringBuilder s = new StringBuilder();
        for (byte b : segment.getBytes(StandardCharsets.UTF_8)) {
            char c = (char) (b & 0xff);
            if (c < 128 && (Character.isLetterOrDigit(c) || c == '-' || c == '_' || c == '.' || c == '~')) s.append(c);
            else s.append('%').append(String.format("%02X", b & 0xff));
        }
        return s.toString();
    }

    private static String anchor(PairResult r) { return "pair-" + r.pair().name(); }

    private static String verdictWord(PairResult r) { return r.verdict() == Verdict.OK ? "ok" : r.verdict() == Verdict.UNREADABLE ? "error" : "FAIL"; }

    private static String esc(String s) {
        StringBuilder out = new StringBuilder(s.length() + 16);
        for (int i = 0; i < s.length(); i++) {
            char c = s.charAt(i);
            switch (c) {
                case '&' -> out.append("&amp;");
                case '<' -> out.append("&lt;");
                case '>' -> out.append("&gt;");
                case '"' -> out.append("&quot;");
                case '\'' -> out.append("&#39;");
                default -> out.append(c);
            }
        }
        return out.toString();
    }
}
