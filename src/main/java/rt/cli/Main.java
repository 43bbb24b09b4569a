package rt.cli;

import java.awt.AWTError;
import java.awt.GraphicsEnvironment;
import java.awt.HeadlessException;
import java.io.BufferedOutputStream;
import java.io.FileDescriptor;
import java.io.FileOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.Callable;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import rt.output.PngWriter;
import rt.parse.Diagnostic;
import rt.parse.ReadResult;
import rt.parse.SceneReader;
import rt.parse.SourceInput;
import rt.render.Image;
import rt.render.Mode;
import rt.render.RayStats;
import rt.render.RenderOptions;
import rt.render.Renderer;
import rt.window.ViewWindow;

/** {@code java -jar rt.jar [options] [FILE...] < scene.rts > out.png} */
@Command(name = "rt", mixinStandardHelpOptions = true, versionProvider = Main.Version.class, sortOptions = false,
        description = {
            "Renders an RTS scene, read from standard input (or from the FILEs, concatenated in order), "
                    + "and writes a PNG image to standard output or to the --output file (or, with --window, "
                    + "shows it in a window you can move the view in).", ""},
        footer = {"", "Exit status:", "  0  image written (input messages, if any, were printed), or the window closed",
            "  1  --strict, and the input had warnings or errors: no image", "  2  bad command line",
            "  3  input unreadable, output unwritable, or standard output is a terminal;",
            "     or --window found no display",
            "  4  internal error",
            "", "Messages about the input go to standard error as FILE:LINE: warning|error: text",
            "(rts:LINE when the scene comes from standard input)",
            "", "Example: java -jar rt.jar < scene.rts > out.png"})
public final class Main implements Callable<Integer> {
    @Parameters(arity = "0..*", paramLabel = "FILE", description = "scene files, read in order as one input (default: standard input)")
    private List<Path> files = new ArrayList<>();

    @Option(names = {"-o", "--output"}, paramLabel = "FILE", description = "write the PNG here instead of standard output")
    private Path output;

    @Option(names = "--size", paramLabel = "WxH", converter = SizeConverter.class, description = "image size (default: 512x512)")
    Size size = new Size(512, 512);

    @Option(names = "--threads", paramLabel = "N", description = "render threads (default: all cores, ${DEFAULT-VALUE}); the image is the same for any N")
    private int threads = Runtime.getRuntime().availableProcessors();

    @Option(names = "--spp", paramLabel = "N", description = "samples per pixel, stratified over the pixel (default: 1, the reference;"
            + " with --adaptive the most per pixel, default 64)")
    private Integer samples; // null: not given

    /** With --adaptive and no --spp, refinement may go up to this many samples per pixel. */
    static final int DEFAULT_ADAPTIVE_SAMPLES = 64;

    @Option(names = "--adaptive", description = "adaptive anti-aliasing: 1 sample per pixel, more only where the image needs them, --spp at most")
    private boolean adaptive;

    @Option(names = "--threshold", paramLabel = "T", description = "with --adaptive: refine while a pixel's contrast or error exceeds T of 255 levels (default: 2)")
    private Double threshold; // null: not given

    @Option(names = "--precise", description = "precise mode: renormalised curved-triangle normals, scale-aware shadow rays")
    private boolean precise;

    @Option(names = "--strict", description = "any warning or error in the input: exit 1 without writing an image")
    private boolean strict;

    @Option(names = "--window", description = "show the scene in a window instead of writing a PNG: arrow keys turn, W/S/A/D move, R resets, Ctrl+S saves the view (docs/window.md)")
    private boolean window;

    @Option(names = "--stats", description = "print scene, acceleration and ray statistics to standard error")
    private boolean stats;

    @Option(names = "--explain", paramLabel = "X,Y", description = "instead of an image, write the ray tree behind pixel"
            + " (X, Y) (0,0 top left) with the scene lines it came from, as rendered with the other options; repeatable")
    private List<String> explain = new ArrayList<>();

    @Option(names = "--explain-format", paramLabel = "FORMAT", description = "text (default) or json (one document a line)")
    private String explainFormat; // null: not given

    private final PrintStream err;

    Main(PrintStream err) { this.err = err; }

    public static void main(String[] args) {
        System.exit(run(args, System.err));
    }

    /** Runs the command line as {@code main} would, messages to {@code err}; returns the exit status. */
    public static int run(String[] args, PrintStream err) {
        Main direct = FastPath.parse(args, err);
        if (direct != null) return direct.callReportingErrors();
        CommandLine cl = new CommandLine(new Main(err));
        cl.setErr(new java.io.PrintWriter(err, true));
        cl.setExecutionExceptionHandler((e, cmd, parsed) -> crashed(e, err));
        cl.setParameterExceptionHandler((e, a) -> {
            err.println("rt: " + e.getMessage());
            err.println("Try 'rt --help' for the options.");
            return ExitCode.USAGE;
        });
        try {
            return cl.execute(args);
        } catch (Error e) { // picocli hands on Errors; no stack trace reaches the user
            return crashed(e, err);
        }
    }

    /** The one-line report of a failure inside rt (a bug, or memory too small for the scene). */
    private static int crashed(Throwable e, PrintStream err) {
        if (e instanceof OutOfMemoryError) {
            err.println("rt: out of memory: the scene needs more than the " + (Runtime.getRuntime().maxMemory() >> 20)
                    + " MB Java was given (run java -Xmx...)");
        } else {
            err.println("rt: internal error: " + e + " (please report it, with the scene)");
            if (System.getenv("RT_DEBUG") != null) e.printStackTrace(err);
        }
        return ExitCode.INTERNAL;
    }

    @Override
    public Integer call() throws IOException {
        if (threads < 1) return usage("--threads must be at least 1");
        int spp = samples != null ? samples : adaptive ? DEFAULT_ADAPTIVE_SAMPLES : 1;
        if (spp < 1) return usage("--spp must be at least 1");
        if (threshold != null && (!(threshold >= 0) || Double.isInfinite(threshold))) {
            return usage("--threshold must be a number at least 0");
        }
        if (threshold != null && !adaptive) err.println("rt: warning: --threshold has no effect without --adaptive");
        if (adaptive) {
            long used = 1; // the adaptive sampler's levels have 4^L samples
            while (used * 4 <= spp) used *= 4;
            if (used != spp) err.println("rt: warning: --adaptive refines in powers of 4: at most " + used + " samples per pixel, not " + spp);
        }
        if (window && output != null) return usage("--window shows the image in a window; it cannot be used with -o");
        int[] pixels = null;
        if (!explain.isEmpty()) {
            if (window) return usage("--explain writes an explanation, not a window; it cannot be used with --window");
            if (explainFormat != null && !explainFormat.equals("text") && !explainFormat.equals("json")) {
                return usage("--explain-format must be text or json, not '" + explainFormat + "'");
            }
            pixels = new int[2 * explain.size()];
            String problem = ExplainCommand.parse(explain, size.width(), size.height(), pixels);
            if (problem != null) return usage("--explain " + problem);
            if (stats) err.println("rt: warning: --stats has no effect with --explain");
        } else if (explainFormat != null) {
            err.println("rt: warning: --explain-format has no effect without --explain");
        }
        if (pixels == null && !window && output == null && Terminal.isTerminal(1)) {
            err.println("rt: standard output is a terminal; not writing PNG bytes there.");
            err.println("Redirect it, as in: rt < scene.rts > out.png   (or use -o out.png)");
            return ExitCode.IO;
        }
        long start = System.nanoTime();
        ReadResult read;
        try (SourceInput in = input()) {
            read = SceneReader.read(in);
        } catch (NoSuchFileException e) {
            err.println("rt: cannot read " + e.getFile() + ": no such file");
            return ExitCode.IO;
        } catch (IOException e) {
            err.println("rt: cannot read the input: " + e.getMessage());
            return ExitCode.IO;
        }
        long readNanos = System.nanoTime() - start;
        for (Diagnostic d : read.diagnostics()) err.println(d.format(read.sources()));
        if (strict && !read.diagnostics().isEmpty()) {
            err.println("rt: --strict: " + read.diagnostics().size() + " problem(s) in the input; no image written");
            return ExitCode.INPUT_REJECTED;
        }

        RenderOptions options = new RenderOptions(size.width(), size.height(), spp, precise ? Mode.PRECISE : Mode.REFERENCE, threads,
                adaptive, threshold == null ? RenderOptions.DEFAULT_THRESHOLD : threshold);
        if (window) return showWindow(read.scene(), options);
        if (pixels != null) return ExplainCommand.write(read, options, pixels, "json".equals(explainFormat), output, err);
        long compileStart = System.nanoTime();
        Renderer renderer = new Renderer(read.scene(), options);
        rt.scene.Camera camera = read.scene().camera();
        int lines = read.lines();
        read = null; // the renderer keeps what it needs: let the scene model go before the BVH build
        renderer.prepare();
        long renderStart = System.nanoTime();
        Image image;
        if (Terminal.isTerminal(2)) {
            int tiles = Renderer.tileCount(options.width(), options.height());
            ProgressBar bar = new ProgressBar(err, tiles);
            image = renderer.render(camera, options.width(), options.height(), options.samples(), () -> false, bar);
            bar.finish();
        } else {
            image = renderer.render(camera);
        }
        long renderNanos = System.nanoTime() - renderStart;

        try (OutputStream out = output == null
                ? new BufferedOutputStream(new FileOutputStream(FileDescriptor.out), 1 << 16)
                : new BufferedOutputStream(Files.newOutputStream(output), 1 << 16)) {
            PngWriter.write(image, out);
        } catch (IOException e) {
            err.println("rt: cannot write the image" + (output == null ? "" : " to " + output) + ": " + e.getMessage());
            return ExitCode.IO;
        }
        if (stats) {
            RayStats r = renderer.lastStats();
            err.printf("rt: %d lines read in %.1f ms%n", lines, readNanos / 1e6);
            err.printf("rt: %d primitives (%d triangles stored, %d mesh instances), %d BVH nodes built in %.1f ms"
                    + " (scene set-up %.1f ms)%n", renderer.primitiveCount(), renderer.storedTriangleCount(),
                    renderer.meshInstanceCount(), renderer.bvhNodeCount(), renderer.bvhBuildNanos() / 1e6,
                    (renderStart - compileStart) / 1e6);
            err.printf("rt: rays: %d primary, %d shadow, %d reflection%n", r.primary(), r.shadow(), r.reflection());
            err.printf("rt: render %.1f ms with %d threads, %.2f M rays/s%n", renderNanos / 1e6, threads,
                    r.total() / (renderNanos / 1e3));
        }
        return ExitCode.OK;
    }

    private int showWindow(rt.scene.Scene scene, RenderOptions options) {
        if (GraphicsEnvironment.isHeadless()) return noDisplay("no display (is DISPLAY set?)");
        try {
            ViewWindow.showAndWait(scene, options, Path.of("").toAbsolutePath(), System.out, err);
        } catch (HeadlessException | AWTError e) {
            return noDisplay(e.getMessage());
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
        return ExitCode.OK;
    }

    private int noDisplay(String why) {
        err.println("rt: --window cannot open a window: " + why);
        return ExitCode.IO;
    }

    /** {@link #call()} with the execution exception handler's behaviour, for the fast path. */
    private int callReportingErrors() {
        try {
            return call();
        } catch (Exception | Error e) {
            return crashed(e, err);
        }
    }

    /**
     * The common command lines (no arguments, or only well-formed options and files) parsed
     * by hand: picocli's reflection and class loading cost about 0.1 s of a 0.3 s run.
     * Anything else (help, version, a bad or unknown option) returns null and goes to picocli,
     * which owns every message.
     */
    static final class FastPath {
        private FastPath() {}

        static Main parse(String[] args, PrintStream err) {
            Main m = new Main(err);
            try {
                for (int i = 0; i < args.length; i++) {
                    String a = args[i];
                    String value = null;
                    int eq = a.indexOf('=');
                    if (a.startsWith("--") && eq > 0) {
                        value = a.substring(eq + 1);
                        a = a.substring(0, eq);
                    }
                    switch (a) {
                        case "--precise" -> { if (value != null) return null; m.precise = true; }
                        case "--strict" -> { if (value != null) return null; m.strict = true; }
                        case "--stats" -> { if (value != null) return null; m.stats = true; }
                        case "--adaptive" -> { if (value != null) return null; m.adaptive = true; }
                        case "-o", "--output", "--size", "--threads", "--spp", "--threshold" -> {
                            if (value == null) {
                                if (i + 1 >= args.length) return null;
                                value = args[++i];
                            }
                            if (value.isEmpty() || value.startsWith("-")) return null;
                            switch (a) {
                                case "--size" -> m.size = new SizeConverter().convert(value);
                                case "--threads" -> m.threads = Integer.parseInt(value);
                                case "--spp" -> m.samples = Integer.parseInt(value);
                                case "--threshold" -> m.threshold = Double.parseDouble(value);
                                default -> m.output = Path.of(value);
                            }
                        }
                        default -> {
                            if (a.startsWith("-") || value != null) return null;
                            m.files.add(Path.of(a));
                        }
                    }
                }
            } catch (RuntimeException e) { // a malformed value: picocli reports it
                return null;
            }
            return m;
        }
    }

    private int usage(String message) {
        err.println("rt: " + message);
        return ExitCode.USAGE;
    }

    /** Standard input, or the FILEs as one input whose lines messages name by file. */
    private SourceInput input() throws IOException {
        if (files.isEmpty()) {
            if (Terminal.isTerminal(0)) err.println("rt: reading the scene from the terminal; end it with Ctrl-D");
            return SourceInput.of(System.in);
        }
        return SourceInput.open(files);
    }

    /** An image size in pixels. */
    record Size(int width, int height) {}

    /** Parses {@code WxH}. */
    static final class SizeConverter implements CommandLine.ITypeConverter<Size> {
        @Override
        public Size convert(String value) {
            String[] parts = value.toLowerCase(java.util.Locale.ROOT).split("x");
            try {
                if (parts.length == 2) {
                    int w = Integer.parseInt(parts[0].trim()), h = Integer.parseInt(parts[1].trim());
                    if (w >= 1 && h >= 1 && (long) w * h <= 1L << 28) return new Size(w, h);
                }
            } catch (NumberFormatException ignored) {
                // reported below
            }
            throw new CommandLine.TypeConversionException("'" + value + "' is not an image size WxH"
                    + " (for example 512x512; each at least 1, at most 2^28 pixels in all)");
        }
    }

    static final class Version implements CommandLine.IVersionProvider {
        @Override
        public String[] getVersion() {
            String v = Main.class.getPackage().getImplementationVersion();
            return new String[] {"rt " + (v == null ? "(development build)" : v)};
        }
    }
}
