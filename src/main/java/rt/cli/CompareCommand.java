package rt.cli;

import java.io.IOException;
import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import rt.compare.Comparison;
import rt.compare.HeatFiles;
import rt.compare.HeatSink;
import rt.compare.HtmlReport;
import rt.compare.Pair;
import rt.compare.PairResult;
import rt.compare.Tolerance;

/** {@code rt compare EXPECTED ACTUAL}: the command line of {@link rt.compare}. */
@Command(name = "compare", mixinStandardHelpOptions = true, versionProvider = Main.Version.class, sortOptions = false,
        header = "Compares images, or folders of them, pixel by pixel",
        description = {
            "Compares images: two image files, or two folders whose NAME.png files are matched by name "
                    + "(an image missing on either side fails). Prints one line per pair (name, largest channel "
                    + "difference, pixels more than --max levels off, PSNR, ok or FAIL), then a summary.", ""},
        exitCodeListHeading = "%nExit status:%n",
        exitCodeList = {"0:every pair is within --max/--frac", "1:some pair is not, differs in size, or is missing",
            "2:bad command line", "3:an image is unreadable or a path does not exist, or --heat/--report cannot be written"},
        footer = {"", "Colours are compared on red, green and blue in levels 0-255 (alpha is ignored).",
            "", "Examples:",
            "  rt compare expected.png mine.png",
            "  rt compare --report report.html expected-images/course renders"})
final class CompareCommand implements Callable<Integer> {
    @Parameters(index = "0", paramLabel = "EXPECTED", description = "the expected image, or a folder of them")
    private Path expected;

    @Parameters(index = "1", paramLabel = "ACTUAL", description = "the image to check, or a folder of them")
    private Path actual;

    @Option(names = "--max", paramLabel = "N", description = "a pixel is off when a channel differs by more than N levels of 255 (default: 1)")
    private int max = Tolerance.DEFAULT.levels();

    @Option(names = "--frac", paramLabel = "PCT", description = "a pair is within when at most PCT %% of its pixels are off (default: 0)")
    private double frac = Tolerance.DEFAULT.percent();

    @Option(names = "--heat", paramLabel = "FILE|DIR", description = "write a heat map of the differences: a PNG file, or for folders a folder of NAME.png"
            + " (equal pixels: the expected image dimmed; different ones: blue 1 level ... red 64 ... white 255)")
    private Path heat;

    @Option(names = "--report", paramLabel = "FILE.html", description = "write a page showing expected, actual and heat map side by side, worst first;"
            + " its images go to FILE-files/ beside it (move or zip the two together)")
    private Path report;

    private final PrintStream out, err;

    CompareCommand(PrintStream out, PrintStream err) {
        this.out = out;
        this.err = err;
    }

    @Override
    public Integer call() {
        Tolerance tolerance;
        List<Pair> pairs;
        try {
            tolerance = new Tolerance(max, frac);
            pairs = Pair.of(expected, actual);
        } catch (IllegalArgumentException e) {
            err.println("rt compare: " + e.getMessage());
            return ExitCode.USAGE;
        } catch (NoSuchFileException e) {
            err.println("rt compare: cannot read " + e.getFile() + ": no such file or folder");
            return ExitCode.IO;
        } catch (IOException e) {
            err.println("rt compare: cannot read the input: " + e.getMessage());
            return ExitCode.IO;
        }
        if (pairs.isEmpty()) {
            err.println("rt compare: no .png files in " + expected + " or " + actual);
            return ExitCode.DIFFERENT;
        }
        boolean folders = Files.isDirectory(expected);
        if (heat != null && (same(heat, expected) || same(heat, actual))) {
            err.println("rt compare: --heat " + heat + " would overwrite the images being compared; name another " + (folders ? "folder" : "file"));
            return ExitCode.USAGE;
        }
        List<HeatSink> sinks = new ArrayList<>();
        if (heat != null) sinks.add(new HeatFiles(heat, folders));
        HtmlReport page = report == null ? null : new HtmlReport(report);
        if (page != null) sinks.add(page);

        int width = 0;
        for (Pair p : pairs) width = Math.max(width, p.name().length());
        List<PairResult> results = new ArrayList<>(pairs.size());
        try {
            for (Pair p : pairs) {
                PairResult r = Comparison.compare(p, tolerance, sinks);
                out.println(r.line(width));
                results.add(r);
            }
            if (page != null) page.write(results, tolerance, expected.toString(), actual.toString());
        } catch (IOException e) {
            err.println("rt compare: cannot write the " + (page != null && heat == null ? "report" : "heat map or report") + ": " + describe(e));
            return ExitCode.IO;
        }
        out.println(Comparison.summary(results, tolerance));
        out.flush();
        if (page != null) err.println("rt compare: report written to " + report + " (its images in " + page.assets().getFileName() + "/)");
        return switch (Comparison.outcome(results)) {
            case ALL_WITHIN -> ExitCode.OK;
            case SOME_DIFFER -> ExitCode.DIFFERENT;
            case UNREADABLE -> ExitCode.IO;
        };
    }

    /** An I/O failure in words: the file and the reason, without Java's class names. */
    private static String describe(IOException e) {
        if (e instanceof java.nio.file.FileSystemException f) {
            return f.getFile() + ": " + (f.getReason() != null ? f.getReason() : e instanceof NoSuchFileException ? "no such file or folder"
                    : e instanceof java.nio.file.AccessDeniedException ? "permission denied" : "cannot be written");
        }
        return e.getMessage();
    }

    private static boolean same(Path a, Path b) { return a.toAbsolutePath().normalize().equals(b.toAbsolutePath().normalize()); }
}
